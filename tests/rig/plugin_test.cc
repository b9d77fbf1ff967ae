// The plugin loader: the in-tree mock plugin loads and works; broken plugins are
// reported with the file, the folder and the reason.
#include "tests/rig/backend_cases.h"

#include "rig/plugin_api.h"
#include "rig/plugin_elf.h"
#include "rig/plugin_loader.h"

#include <gmock/gmock.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>

namespace eyehand::rig::testing {
namespace {

const std::filesystem::path kGood = EYEHAND_PLUGIN_DIR;
const std::filesystem::path kBad = EYEHAND_BAD_PLUGIN_DIR;

TEST(PluginLoader, FindsTheMockPluginAndChecksItsAbi) {
  const auto reports = scan_plugins({kGood});
  const PluginReport* mock = nullptr;
  for (const auto& r : reports) {
    if (r.name == "loaded_mock") mock = &r;
  }
  ASSERT_NE(mock, nullptr);
  EXPECT_TRUE(mock->loaded) << mock->error;
  EXPECT_EQ(mock->library->descriptor().abi_version, kRigPluginAbiVersion);
  EXPECT_EQ(mock->search_dir, kGood);
  EXPECT_EQ(fingerprint_differences(mock->library->descriptor().build), "");
}

TEST(PluginLoader, AFingerprintMismatchNamesThePartAndBothValues) {
  const auto file = kBad / "libeyehand_wrong_fingerprint_plugin.so";
  try {
    PluginLibrary::open(file, kBad);
    FAIL();
  } catch (const PluginError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(std::string("OpenCV: plugin '0.0.0-elsewhere', this program '") + CV_VERSION + "'"), std::string::npos)
        << what;
    EXPECT_EQ(what.find("compiler:"), std::string::npos) << "only the part that differs: " << what;
  }
}

TEST(PluginLoader, TheFingerprintSaysHowThisProgramWasBuilt) {
  const EyehandRigBuildFingerprint& f = program_build_fingerprint();
  EXPECT_EQ(std::string(f.opencv), CV_VERSION);
  const std::string headers = f.interface_headers;
  EXPECT_EQ(headers.find(" | "), 64u) << "a SHA-256 in hex, then one per header: " << headers;
  EXPECT_NE(headers.find(" | joint_group.h "), std::string::npos) << headers;
  EXPECT_EQ(describe_fingerprint(f).find("compiler"), std::string::npos) << "which compiler is no part of it";
  EXPECT_NE(describe_fingerprint(f).find("BackendContext " + std::to_string(sizeof(BackendContext)) + "/" +
                                         std::to_string(alignof(BackendContext))),
            std::string::npos)
      << describe_fingerprint(f);
  EXPECT_NE(std::string(f.standard_library).find("_GLIBCXX_USE_CXX11_ABI=" + std::to_string(_GLIBCXX_USE_CXX11_ABI)),
            std::string::npos)
      << f.standard_library;
  EXPECT_NE(describe_fingerprint(f).find("Eigen: " + std::to_string(EIGEN_WORLD_VERSION) + "."), std::string::npos);
}

// The standard output of a shell command.
std::string shell_output(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  pclose(pipe);
  return out;
}

// yaml-cpp has no version macro: its part of the fingerprint is the version and a hash over
// the headers the compiler read, here recomputed by coreutils from the same files.
TEST(PluginLoader, TheYamlCppPartHashesTheHeadersCompiledAgainst) {
  const std::string include_dir = EYEHAND_YAML_CPP_INCLUDE_DIRS;
  ASSERT_EQ(include_dir.find(';'), std::string::npos) << "one include directory expected: " << include_dir;
  const std::string expected = shell_output(
      "cd '" + include_dir + "' && find yaml-cpp -name '*.h' -type f | LC_ALL=C sort | "
      "while read -r f; do printf '%s %s\\n' \"$f\" \"$(sha256sum < \"$f\" | cut -c1-64)\"; done | sha256sum | cut -c1-64");
  ASSERT_EQ(expected.size(), 65u) << expected;
  const std::string yaml_cpp = program_build_fingerprint().yaml_cpp;
  EXPECT_NE(yaml_cpp.find(", headers " + expected.substr(0, 64)), std::string::npos) << yaml_cpp;
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(yaml_cpp[0]))) << "starts with the version: " << yaml_cpp;
}

TEST(PluginLoader, APluginThatDoesNotStateItsYamlCppIsRefused) {
  const auto file = kBad / "libeyehand_unstated_yaml_cpp_plugin.so";
  try {
    PluginLibrary::open(file, kBad);
    FAIL() << "loaded";
  } catch (const PluginError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("yaml-cpp: plugin 'not stated (build the plugin with eyehand_rig_plugin())', this program '" +
                        std::string(program_build_fingerprint().yaml_cpp) + "'"),
              std::string::npos)
        << what;
  }
}

const std::filesystem::path kAbi = EYEHAND_ABI_PLUGIN_DIR;

// Why the loader refuses the ABI probe plugin built as `variant`, "" when it loads it.
std::string refusal(const std::string& variant) {
  try {
    PluginLibrary::open(kAbi / plugin_file_name("abi_" + variant), kAbi);
    return "";
  } catch (const PluginError& e) {
    return e.what();
  }
}

// -mavx2 raises Eigen's alignment to 32 bytes (Eigen's documentation: AVX needs 32), which
// changes BackendContext (it holds an Isometry3d): refused, by the alignment and the types.
TEST(PluginAbi, APluginBuiltWithAvx2IsRefusedByEigensAlignmentAndTheTypesItChanges) {
  const std::string why = refusal("avx2");
  ASSERT_FALSE(why.empty()) << "loaded";
  EXPECT_THAT(why, ::testing::HasSubstr("Eigen: plugin '3.4.0, EIGEN_MAX_STATIC_ALIGN_BYTES=32, EIGEN_MAX_ALIGN_BYTES=32', "
                                        "this program '" + std::string(program_build_fingerprint().eigen) + "'"));
  EXPECT_THAT(why, ::testing::HasSubstr("BackendContext: plugin "));
  EXPECT_THAT(why, ::testing::HasSubstr("aligned to 32, this program " + std::to_string(sizeof(BackendContext)) +
                                        " bytes aligned to " + std::to_string(alignof(BackendContext))));
  EXPECT_THAT(why, ::testing::Not(::testing::HasSubstr("std::string:"))) << "only the types that differ";
}

// _GLIBCXX_DEBUG swaps std::vector for the debug one, of another size: refused by name.
TEST(PluginAbi, APluginBuiltWithGlibcxxDebugIsRefused) {
  const std::string why = refusal("glibcxx_debug");
  ASSERT_FALSE(why.empty()) << "loaded";
  EXPECT_THAT(why, ::testing::HasSubstr("_GLIBCXX_DEBUG=1', this program '"));
  EXPECT_THAT(why, ::testing::HasSubstr("std::vector<double>: plugin "));
  EXPECT_THAT(why, ::testing::HasSubstr("this program " + std::to_string(sizeof(std::vector<double>)) + " bytes"));
}

// clang against the same libstdc++ and headers lays every type out as gcc does: accepted,
// and its objects work across the boundary.
TEST(PluginAbi, APluginBuiltWithClangAgainstTheSameLibrariesLoadsAndRuns) {
  ASSERT_EQ(refusal("clang"), "");
  Rig rig(config_from_text("name: clang\nplugin_path: [\"" + kAbi.string() +
                           "\"]\ncomponents:\n  arm: {backend: abi_clang, start: 0.25}\n"));
  rig.activate();
  JointGroupState state;
  ASSERT_TRUE(rig.arm().read(state));
  EXPECT_EQ(state.position, std::vector<double>{0.25});
  EXPECT_EQ(rig.arm().spec().joints.at(0).name, "abi_joint");
  ASSERT_TRUE(rig.arm().write(JointCommand::position({-0.5})));
  for (int t = 0; t < 12; ++t) ASSERT_TRUE(rig.step());
  ASSERT_TRUE(rig.arm().read(state));
  EXPECT_EQ(state.position, std::vector<double>{-0.5});
  EXPECT_EQ(state.stamp.domain, ClockDomain::kHostSteady);
  rig.cleanup();
}

// A plugin built with -fsanitize=address needs libasan, whose runtime ends a process it is
// loaded into late ("does not come first"): refused before it is opened, so that listing a
// folder with one in it survives. In a program built with ASan (the sanitizer tree) it loads.
TEST(PluginAbi, AnAsanPluginIsRefusedByAProgramWithoutAsanAndTheListingSurvives) {
  const auto needed = elf_needed_libraries(kAbi / plugin_file_name("abi_asan"));
  EXPECT_TRUE(std::any_of(needed.begin(), needed.end(), [](const std::string& l) { return l.rfind("libasan.so", 0) == 0; }))
      << needed.size() << " libraries needed";
  const auto reports = scan_plugins({kAbi});
  EXPECT_EQ(reports.size(), 4u) << "avx2, glibcxx_debug, asan, clang";
#if defined(__SANITIZE_ADDRESS__)
  EXPECT_EQ(refusal("asan"), "");
#else
  EXPECT_THAT(refusal("asan"), ::testing::HasSubstr("cannot be loaded: it needs the sanitizer runtime libasan.so"));
#endif
}

// The libraries a plugin needs, as binutils' readelf lists them.
TEST(PluginAbi, TheNeededLibrariesAreTheElfDynamicSections) {
  const auto file = kGood / "libeyehand_loaded_mock_plugin.so";
  FILE* pipe = popen(("readelf -d '" + file.string() + "'").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::vector<std::string> expected;
  char line[1024];
  while (std::fgets(line, sizeof line, pipe)) {
    const std::string text = line;
    const auto open = text.find("(NEEDED)");
    if (open == std::string::npos) continue;
    const auto a = text.find('[', open), b = text.find(']', open);
    expected.push_back(text.substr(a + 1, b - a - 1));
  }
  pclose(pipe);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(elf_needed_libraries(file), expected);
  EXPECT_TRUE(elf_needed_libraries(kBad / "no_such_file.so").empty());
}

// The first 16 hex digits of `sha256sum FILE`, by coreutils.
std::string sha256_prefix(const std::filesystem::path& file) {
  FILE* pipe = popen(("sha256sum < '" + file.string() + "'").c_str(), "r");
  char buf[80] = {};
  const bool read = pipe && std::fgets(buf, sizeof buf, pipe);
  if (pipe) pclose(pipe);
  return read ? std::string(buf, 16) : "";
}

// A plugin compiled against another yaml-cpp header (or rig header) is refused naming that
// file; each header's digest is the file's own, as coreutils computes it.
TEST(PluginAbi, AChangedHeaderIsNamedByFile) {
  const EyehandRigBuildFingerprint& program = program_build_fingerprint();
  const std::string header = "yaml-cpp/node/node.h";
  const std::string digest = sha256_prefix(std::filesystem::path(EYEHAND_YAML_CPP_INCLUDE_DIRS) / header);
  std::string yaml = program.yaml_cpp;
  const auto at = yaml.find(" | " + header + " " + digest);
  ASSERT_NE(at, std::string::npos) << header << " " << digest << " not in " << yaml;
  yaml.replace(at + 4 + header.size(), 16, "0123456789abcdef");
  EyehandRigBuildFingerprint changed = program;
  changed.yaml_cpp = yaml.c_str();
  EXPECT_EQ(fingerprint_differences(changed), "yaml-cpp: headers that differ: yaml-cpp/node/node.h (changed)");

  std::string rig = program.interface_headers;
  const auto joint_group = rig.find(" | joint_group.h ");
  ASSERT_NE(joint_group, std::string::npos);
  rig.replace(joint_group + 17, 16, "0123456789abcdef");
  changed = program;
  changed.interface_headers = rig.c_str();
  EXPECT_EQ(fingerprint_differences(changed), "rig interface headers: headers that differ: joint_group.h (changed)");
}

// `nm -D --defined-only`: the symbols a library exports.
std::vector<std::string> exported_symbols(const std::filesystem::path& library) {
  const std::string command = "nm -D --defined-only '" + library.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::vector<std::string> symbols;
  char line[4096];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string text(line);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    const auto space = text.rfind(' ');
    symbols.push_back(space == std::string::npos ? text : text.substr(space + 1));
  }
  if (pclose(pipe) != 0) throw std::runtime_error(command + " failed");
  return symbols;
}

TEST(PluginLoader, APluginExportsOnlyItsEntryPoint) {
  const auto symbols = exported_symbols(kGood / "libeyehand_loaded_mock_plugin.so");
  EXPECT_EQ(symbols, std::vector<std::string>{EYEHAND_RIG_PLUGIN_ENTRY_POINT})
      << symbols.size() << " symbols exported, the first: " << (symbols.empty() ? "" : symbols.front());
}

TEST(PluginLoader, ARigOpensOnlyThePluginsOfTheBackendsItNames) {
  // The folder holds three broken plugins; a rig of built-in backends never opens them.
  Rig rig(config_from_text(mock_rig_yaml("mock", "plugin_path: [\"" + kBad.string() + "\"]\n")));
  rig.configure();
  EXPECT_TRUE(rig.registry()->plugin_reports().empty());
  // Naming one opens that one file, and its refusal is the configuration error.
  Rig wrong(config_from_text(mock_rig_yaml("wrong_abi", "plugin_path: [\"" + kBad.string() + "\"]\n")));
  EXPECT_THAT([&] { wrong.configure(); }, ::testing::ThrowsMessage<ConfigError>(::testing::AllOf(
                                              ::testing::HasSubstr("libeyehand_wrong_abi_plugin.so"),
                                              ::testing::HasSubstr("ABI version"))));
  ASSERT_EQ(wrong.registry(), nullptr) << "released with the failed configure";
}

TEST(PluginLoader, AMissingPluginIsReportedWithItsNearMisses) {
  TempDir tmp("near_miss");
  for (const char* name : {"libeyehand_ghost_plugin.so.1", "libeyehand_ghost.so", "libeyehand_gohst_plugin.so",
                           "libeyehand_other_plugin.so", "notes.txt"}) {
    std::ofstream(tmp.path() / name) << "x";
  }
  Rig rig(config_from_text(mock_rig_yaml("ghost", "plugin_path: [\"" + tmp.path().string() + "\"]\n")));
  try {
    rig.configure();
    FAIL();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown backend 'ghost'"), std::string::npos) << what;
    EXPECT_NE(what.find("no plugin file libeyehand_ghost_plugin.so"), std::string::npos) << what;
    EXPECT_NE(what.find(tmp.path().string() + ","), std::string::npos) << "the folders searched: " << what;
    for (const char* near : {"libeyehand_ghost_plugin.so.1", "libeyehand_ghost.so", "libeyehand_gohst_plugin.so"}) {
      EXPECT_NE(what.find((tmp.path() / near).string()), std::string::npos) << near << ": " << what;
    }
    EXPECT_EQ(what.find("libeyehand_other_plugin.so"), std::string::npos) << what;
    EXPECT_EQ(what.find("notes.txt"), std::string::npos) << what;
  }
}

TEST(PluginLoader, MissingEntryPointIsNamed) {
  const auto file = kBad / "libeyehand_no_entry_point_plugin.so";
  try {
    PluginLibrary::open(file, kBad);
    FAIL();
  } catch (const PluginError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(kBad.string()), std::string::npos) << what;
    EXPECT_NE(what.find("missing symbol 'eyehand_rig_plugin_v1'"), std::string::npos) << what;
  }
}

TEST(PluginLoader, WrongAbiVersionIsNamed) {
  const auto file = kBad / "libeyehand_wrong_abi_plugin.so";
  try {
    PluginLibrary::open(file, kBad);
    FAIL();
  } catch (const PluginError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("ABI version " + std::to_string(kRigPluginAbiVersion + 998)), std::string::npos) << what;
    EXPECT_NE(what.find("needs version " + std::to_string(kRigPluginAbiVersion)), std::string::npos) << what;
  }
}

TEST(PluginLoader, UnloadableFileGivesTheDlerrorText) {
  TempDir tmp("garbage");
  const auto file = tmp.path() / "libeyehand_garbage_plugin.so";
  {
    std::ofstream out(file);
    for (int i = 0; i < 64; ++i) out << "not an ELF file, ";  // long enough to be read as a header
  }
  const auto reports = scan_plugins({tmp.path()});
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_FALSE(reports[0].loaded);
  EXPECT_NE(reports[0].error.find(file.string()), std::string::npos) << reports[0].error;
  EXPECT_NE(reports[0].error.find("cannot be loaded"), std::string::npos) << reports[0].error;
  EXPECT_NE(reports[0].error.find("invalid ELF header"), std::string::npos) << "dlerror text: " << reports[0].error;
}

TEST(PluginLoader, ScanReportsEveryBrokenPluginWithoutThrowing) {
  const auto reports = scan_plugins({kBad, "/no/such/folder"});
  ASSERT_EQ(reports.size(), 4u);
  for (const auto& r : reports) {
    EXPECT_FALSE(r.loaded);
    EXPECT_FALSE(r.error.empty());
  }
}

TEST(PluginLoader, SearchPathIsConfigThenEnvironmentThenBesideTheProgram) {
  setenv("EYEHAND_PLUGIN_PATH", "/a:/b", 1);
  const auto path = plugin_search_path({"/c"});
  unsetenv("EYEHAND_PLUGIN_PATH");
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0], "/c");
  EXPECT_EQ(path[1], "/a");
  EXPECT_EQ(path[2], "/b");
  EXPECT_EQ(path[3].filename(), "lib");
}

TEST(PluginLoader, EnvironmentVariableComesBeforeTheProgramsFolder) {
  // A copy of the plugin in a folder named by the variable wins; the one beside the
  // program is not opened at all.
  TempDir tmp("env_plugin");
  std::filesystem::copy_file(kGood / "libeyehand_loaded_mock_plugin.so", tmp.path() / "libeyehand_loaded_mock_plugin.so");
  setenv("EYEHAND_PLUGIN_PATH", tmp.path().c_str(), 1);
  Rig rig(config_from_text(mock_rig_yaml("loaded_mock")));
  EXPECT_NO_THROW(rig.configure());
  unsetenv("EYEHAND_PLUGIN_PATH");
  ASSERT_NE(rig.registry(), nullptr);
  const BackendEntry* e = rig.registry()->find("loaded_mock");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(std::filesystem::path(e->origin).parent_path(), tmp.path());
  ASSERT_EQ(rig.registry()->plugin_reports().size(), 1u);
  EXPECT_TRUE(rig.registry()->plugin_reports()[0].loaded);
  rig.cleanup();
}

TEST(PluginLoader, NamingPatternSelectsPluginFiles) {
  EXPECT_TRUE(looks_like_plugin("libeyehand_loaded_mock_plugin.so"));
  EXPECT_TRUE(looks_like_plugin("/x/libeyehand_schunk_plugin.so.1"));
  EXPECT_FALSE(looks_like_plugin("libeyehand_rig.a"));
  EXPECT_FALSE(looks_like_plugin("libeyehand_render.so"));
  EXPECT_FALSE(looks_like_plugin("libfoo_plugin.so"));
}

TEST(PluginLoader, PluginBackendMatchesTheBuiltInMock) {
  // The same description through the plugin and built in gives the same run.
  Rig builtin(config_from_text(mock_rig_yaml()));
  Rig plugin(config_from_text(mock_rig_yaml("loaded_mock", "plugin_path: [\"" + kGood.string() + "\"]\n")));
  builtin.activate();
  plugin.activate();
  EXPECT_EQ(run_and_hash(builtin, 10), run_and_hash(plugin, 10));
  ASSERT_NE(plugin.registry(), nullptr);
  const BackendEntry* e = plugin.registry()->find("loaded_mock");
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->origin.find("libeyehand_loaded_mock_plugin.so"), std::string::npos);
}

// A plugin's own ConfigError (thrown by the Params inside the plugin, from code the
// plugin carries) reaches the caller as the message it wrote: the library is not
// unloaded under the exception while it propagates.
TEST(PluginLoader, APluginsConfigErrorsReachTheCallerWithTheirMessages) {
  const std::string plugin_path = "plugin_path: [\"" + kGood.string() + "\"]\n";
  const struct {
    std::string arm;       // the arm's section, after "backend: loaded_mock"
    std::string expected;  // in the message
  } cases[] = {
      {"    time_constnt: 0.08\n", "test.yaml:10: components.arm.time_constnt: unknown key"},
      {"    time_constant: fast\n", "test.yaml:10: components.arm.time_constant: expected a number, got 'fast'"},
      {"    initial: [1, 2]\n", "test.yaml:10: components.arm.initial: expected 7 numbers (one per joint), got 2"},
  };
  for (const auto& c : cases) {
    const std::string yaml = "name: t\nseed: 1\ntick: 0.04\n" + plugin_path +
                             "components:\n  head: {backend: loaded_mock}\n  stereo: {backend: loaded_mock}\n"
                             "  arm:\n    backend: loaded_mock\n" + c.arm;
    Rig rig(config_from_text(yaml));
    EXPECT_THAT([&] { rig.configure(); }, ::testing::ThrowsMessage<ConfigError>(::testing::HasSubstr(c.expected)))
        << c.arm;
    EXPECT_EQ(rig.lifecycle_state(), LifecycleState::kUnconfigured);
  }
}

TEST(PluginLoader, LibraryOutlivesTheRigThatUsedIt) {
  // Objects made by a plugin are destroyed before its library is closed: configure
  // and clean up repeatedly without crashing.
  Rig rig(config_from_text(mock_rig_yaml("loaded_mock", "plugin_path: [\"" + kGood.string() + "\"]\n")));
  for (int i = 0; i < 3; ++i) {
    rig.activate();
    ASSERT_TRUE(rig.step());
    rig.cleanup();
  }
}

}  // namespace
}  // namespace eyehand::rig::testing
