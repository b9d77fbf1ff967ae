// The plugin loader: the in-tree mock plugin loads and works; broken plugins are
// reported with the file, the folder and the reason.
#include "tests/rig/backend_cases.h"

#include "rig/plugin_loader.h"

#include <fstream>

namespace eyehand::rig::testing {
namespace {

const std::filesystem::path kGood = EYEHAND_PLUGIN_DIR;
const std::filesystem::path kBad = EYEHAND_BAD_PLUGIN_DIR;

TEST(PluginLoader, FindsTheMockPluginAndChecksItsAbi) {
  const auto reports = scan_plugins({kGood});
  const PluginReport* mock = nullptr;
  for (const auto& r : reports) {
    if (r.name == "mock_plugin") mock = &r;
  }
  ASSERT_NE(mock, nullptr);
  EXPECT_TRUE(mock->loaded) << mock->error;
  EXPECT_EQ(mock->library->descriptor().abi_version, kRigPluginAbiVersion);
  EXPECT_EQ(mock->search_dir, kGood);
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
  ASSERT_EQ(reports.size(), 2u);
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
  // program is then reported as a duplicate.
  TempDir tmp("env_plugin");
  std::filesystem::copy_file(kGood / "libeyehand_mock_plugin.so", tmp.path() / "libeyehand_mock_plugin.so");
  setenv("EYEHAND_PLUGIN_PATH", tmp.path().c_str(), 1);
  Rig rig(config_from_text(mock_rig_yaml("mock_plugin")));
  EXPECT_NO_THROW(rig.configure());
  unsetenv("EYEHAND_PLUGIN_PATH");
  ASSERT_NE(rig.registry(), nullptr);
  const BackendEntry* e = rig.registry()->find("mock_plugin");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(std::filesystem::path(e->origin).parent_path(), tmp.path());
  bool duplicate_reported = false;
  for (const auto& r : rig.registry()->plugin_reports()) {
    duplicate_reported |= !r.loaded && r.error.find("already provided by") != std::string::npos;
  }
  EXPECT_TRUE(duplicate_reported);
  rig.cleanup();
}

TEST(PluginLoader, NamingPatternSelectsPluginFiles) {
  EXPECT_TRUE(looks_like_plugin("libeyehand_mock_plugin.so"));
  EXPECT_TRUE(looks_like_plugin("/x/libeyehand_schunk_plugin.so.1"));
  EXPECT_FALSE(looks_like_plugin("libeyehand_rig.a"));
  EXPECT_FALSE(looks_like_plugin("libeyehand_render.so"));
  EXPECT_FALSE(looks_like_plugin("libfoo_plugin.so"));
}

TEST(PluginLoader, PluginBackendMatchesTheBuiltInMock) {
  // The same description through the plugin and built in gives the same run.
  Rig builtin(config_from_text(mock_rig_yaml()));
  Rig plugin(config_from_text(mock_rig_yaml("mock_plugin", "plugin_path: [\"" + kGood.string() + "\"]\n")));
  builtin.activate();
  plugin.activate();
  EXPECT_EQ(run_and_hash(builtin, 10), run_and_hash(plugin, 10));
  ASSERT_NE(plugin.registry(), nullptr);
  const BackendEntry* e = plugin.registry()->find("mock_plugin");
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->origin.find("libeyehand_mock_plugin.so"), std::string::npos);
}

TEST(PluginLoader, LibraryOutlivesTheRigThatUsedIt) {
  // Objects made by a plugin are destroyed before its library is closed: configure
  // and clean up repeatedly without crashing.
  Rig rig(config_from_text(mock_rig_yaml("mock_plugin", "plugin_path: [\"" + kGood.string() + "\"]\n")));
  for (int i = 0; i < 3; ++i) {
    rig.activate();
    ASSERT_TRUE(rig.step());
    rig.cleanup();
  }
}

}  // namespace
}  // namespace eyehand::rig::testing
