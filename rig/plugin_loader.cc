#include "rig/plugin_loader.h"

#include "rig/edit_distance.h"
#include "rig/plugin_api.h"
#include "rig/plugin_elf.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>
#include <system_error>

namespace eyehand::rig {

namespace {
std::string where(const std::filesystem::path& file, const std::filesystem::path& dir) {
  std::string s = "plugin '" + file.string() + "'";
  if (!dir.empty()) s += " (found in search folder '" + dir.string() + "')";
  return s;
}
// The string parts of a fingerprint, in the order they are reported.
struct FingerprintPart {
  const char* name;
  const char* EyehandRigBuildFingerprint::*field;
  bool per_header;  // "<whole> | NAME DIGEST | ...": a mismatch names the headers
};
constexpr FingerprintPart kParts[] = {
    {"rig interface headers", &EyehandRigBuildFingerprint::interface_headers, true},
    {"C++ standard library", &EyehandRigBuildFingerprint::standard_library, false},
    {"yaml-cpp", &EyehandRigBuildFingerprint::yaml_cpp, true},
    {"OpenCV", &EyehandRigBuildFingerprint::opencv, false},
    {"Eigen", &EyehandRigBuildFingerprint::eigen, false},
};

const char* or_none(const char* s) { return s ? s : "(none)"; }

std::vector<std::string> split(const std::string& text, const std::string& separator) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t at; (at = text.find(separator, from)) != std::string::npos; from = at + separator.size())
    out.push_back(text.substr(from, at - from));
  out.push_back(text.substr(from));
  return out;
}

// The headers two "<whole> | NAME DIGEST | ..." lists disagree on: "NAME (changed)",
// "NAME (plugin only)", "NAME (program only)"; "" when the lists have no headers to compare.
std::string differing_headers(const std::string& plugin, const std::string& program) {
  auto headers = [](const std::string& text) {
    std::vector<std::pair<std::string, std::string>> out;
    const std::vector<std::string> items = split(text, " | ");
    for (std::size_t i = 1; i < items.size(); ++i) {
      const auto space = items[i].rfind(' ');
      if (space != std::string::npos) out.emplace_back(items[i].substr(0, space), items[i].substr(space + 1));
    }
    return out;
  };
  const auto a = headers(plugin), b = headers(program);
  if (a.empty() || b.empty()) return "";
  std::vector<std::string> found;
  auto add = [&](const std::string& name, const char* how) { found.push_back(name + " (" + how + ")"); };
  auto named = [](const std::string& name) { return [&name](const auto& h) { return h.first == name; }; };
  for (const auto& header : a) {
    const auto it = std::find_if(b.begin(), b.end(), named(header.first));
    if (it == b.end()) {
      add(header.first, "plugin only");
    } else if (it->second != header.second) {
      add(header.first, "changed");
    }
  }
  for (const auto& header : b)
    if (std::none_of(a.begin(), a.end(), named(header.first))) add(header.first, "program only");
  // Another version differs in most headers: the first few say enough.
  constexpr std::size_t kNamed = 6;
  std::string out;
  for (std::size_t i = 0; i < found.size() && i < kNamed; ++i) out += (i ? ", " : "") + found[i];
  if (found.size() > kNamed) out += " and " + std::to_string(found.size() - kNamed) + " more";
  return out;
}

std::string describe_layout(const EyehandRigTypeLayout& t) {
  return std::to_string(t.size) + " bytes aligned to " + std::to_string(t.align);
}

// "TYPE: plugin ..., this program ..." for every type whose size or alignment differs.
std::string differing_layouts(const EyehandRigBuildFingerprint& plugin, const EyehandRigBuildFingerprint& program) {
  if (!plugin.layouts || plugin.layout_count == 0) return "the plugin states none";
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  for (std::uint32_t i = 0; i < program.layout_count; ++i) {
    const EyehandRigTypeLayout& ours = program.layouts[i];
    const EyehandRigTypeLayout* theirs = nullptr;
    for (std::uint32_t k = 0; k < plugin.layout_count; ++k)
      if (plugin.layouts[k].name && std::strcmp(plugin.layouts[k].name, ours.name) == 0) theirs = &plugin.layouts[k];
    if (!theirs) {
      add(std::string(ours.name) + ": not stated by the plugin");
    } else if (theirs->size != ours.size || theirs->align != ours.align) {
      add(std::string(ours.name) + ": plugin " + describe_layout(*theirs) + ", this program " + describe_layout(ours));
    }
  }
  return out;
}

// The part of a "<version>, headers ... | ..." text before the first comma.
std::string version_of(const std::string& text) { return text.substr(0, text.find(',')); }

}  // namespace

const EyehandRigBuildFingerprint& program_build_fingerprint() {
  static const EyehandRigBuildFingerprint kProgram = EYEHAND_RIG_BUILD_FINGERPRINT;
  return kProgram;
}

std::string fingerprint_differences(const EyehandRigBuildFingerprint& plugin) {
  const EyehandRigBuildFingerprint& program = program_build_fingerprint();
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  for (const FingerprintPart& p : kParts) {
    const char* a = plugin.*p.field;
    const char* b = program.*p.field;
    if (a && b && std::strcmp(a, b) == 0) continue;
    const std::string headers = p.per_header && a && b ? differing_headers(a, b) : "";
    if (headers.empty()) {
      add(std::string(p.name) + ": plugin '" + or_none(a) + "', this program '" + or_none(b) + "'");
      continue;
    }
    std::string line = std::string(p.name) + ": headers that differ: " + headers;
    if (p.field == &EyehandRigBuildFingerprint::yaml_cpp && version_of(a) != version_of(b))
      line += " (version: plugin '" + version_of(a) + "', this program '" + version_of(b) + "')";
    add(line);
  }
  if (const std::string layouts = differing_layouts(plugin, program); !layouts.empty()) add("type layouts: " + layouts);
  return out;
}

std::string describe_fingerprint(const EyehandRigBuildFingerprint& fingerprint) {
  std::string out;
  for (const FingerprintPart& p : kParts) {
    const std::string value = or_none(fingerprint.*p.field);
    // The per-header digests make a long line; the whole hash stands for them here.
    out += std::string(p.name) + ": " + (p.per_header ? split(value, " | ").front() : value) + "\n";
  }
  out += "type layouts (bytes/alignment):";
  for (std::uint32_t i = 0; fingerprint.layouts && i < fingerprint.layout_count; ++i)
    out += std::string(i ? "," : "") + " " + or_none(fingerprint.layouts[i].name) + " " +
           std::to_string(fingerprint.layouts[i].size) + "/" + std::to_string(fingerprint.layouts[i].align);
  out += "\nstated, not compared: " + std::string(or_none(fingerprint.stated)) + "\n";
  return out;
}

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::filesystem::path& file,
                                                   const std::filesystem::path& search_dir) {
  if (const std::string why = unloadable_dependency(elf_needed_libraries(file)); !why.empty())
    throw PluginError(where(file, search_dir) + " cannot be loaded: " + why);
  dlerror();
  // RTLD_LOCAL: two plugins may define the same internal symbols without clashing.
  // RTLD_NODELETE: the code stays mapped after the last dlclose. An exception a plugin
  // threw (its ConfigError's vtable and what() are the plugin's own copies) may still be
  // propagating, or a late call still running on a backend's thread, when the rig lets go
  // of the library: unmapping it then would pull the code out from under them.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) {
    const char* err = dlerror();
    throw PluginError(where(file, search_dir) + " cannot be loaded: " + (err ? err : "unknown dlopen error"));
  }
  // From here on the handle is owned; close it on every failure.
  struct Closer {
    void* h;
    ~Closer() {
      if (h) dlclose(h);
    }
  } closer{handle};
  dlerror();
  void* sym = dlsym(handle, EYEHAND_RIG_PLUGIN_ENTRY_POINT);
  if (!sym) {
    const char* err = dlerror();
    throw PluginError(where(file, search_dir) + " is not an eyehand rig plugin: missing symbol '" +
                      EYEHAND_RIG_PLUGIN_ENTRY_POINT + "'" + (err ? std::string(" (") + err + ")" : ""));
  }
  auto entry = reinterpret_cast<EyehandRigPluginEntryV1>(sym);
  const EyehandRigPluginV1* descriptor = entry();
  if (!descriptor) throw PluginError(where(file, search_dir) + ": " + EYEHAND_RIG_PLUGIN_ENTRY_POINT + "() returned null");
  if (descriptor->abi_version != kRigPluginAbiVersion) {
    throw PluginError(where(file, search_dir) + " was built for rig plugin ABI version " +
                      std::to_string(descriptor->abi_version) + ", this program needs version " +
                      std::to_string(kRigPluginAbiVersion) + ": rebuild it against this eyehand");
  }
  if (const std::string diff = fingerprint_differences(descriptor->build); !diff.empty()) {
    throw PluginError(where(file, search_dir) + " was built differently from this program (" + diff +
                      "): rebuild it against this eyehand, its libraries and its build options");
  }
  if (!descriptor->name || !*descriptor->name) throw PluginError(where(file, search_dir) + " has no backend name");
  if (!descriptor->create) throw PluginError(where(file, search_dir) + " has no create function");
  closer.h = nullptr;
  return std::shared_ptr<PluginLibrary>(new PluginLibrary(handle, file, descriptor));
}

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::filesystem::path>& configured) {
  std::vector<std::filesystem::path> out = configured;
  if (const char* env = std::getenv("EYEHAND_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':')) {
      if (!item.empty()) out.emplace_back(item);
    }
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.has_parent_path()) {
    const std::filesystem::path beside = (exe.parent_path().parent_path() / "lib").lexically_normal();
    if (std::find(out.begin(), out.end(), beside) == out.end()) out.push_back(beside);
  }
  return out;
}

bool looks_like_plugin(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  if (name.rfind("libeyehand_", 0) != 0) return false;
  const auto so = name.find(".so");
  if (so == std::string::npos) return false;
  const std::string stem = name.substr(0, so);
  const std::string suffix = "_plugin";
  return stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string plugin_file_name(const std::string& backend) { return "libeyehand_" + backend + "_plugin.so"; }

std::vector<std::filesystem::path> near_miss_plugin_files(const std::string& backend,
                                                          const std::vector<std::filesystem::path>& search_path) {
  const std::string expected = plugin_file_name(backend);
  const std::string stem = "libeyehand_" + backend;
  std::vector<std::filesystem::path> out;
  for (const auto& dir : search_path) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> found;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name == expected || entry.is_directory(ec)) continue;
      if (name.rfind(stem, 0) == 0 || edit_distance(name, expected) <= 3) found.push_back(entry.path());
    }
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

PluginReport load_named_plugin(const std::string& backend, const std::vector<std::filesystem::path>& search_path) {
  PluginReport r;
  r.name = backend;
  const std::string file_name = plugin_file_name(backend);
  for (const auto& dir : search_path) {
    std::error_code ec;
    const std::filesystem::path file = dir / file_name;
    if (!std::filesystem::exists(file, ec)) continue;
    r.file = file;
    r.search_dir = dir;
    try {
      r.library = PluginLibrary::open(file, dir);
    } catch (const PluginError& e) {
      r.error = e.what();
      return r;
    }
    const std::string named = r.library->descriptor().name;
    if (named != backend) {
      r.error = where(file, dir) + " calls its backend '" + named + "', its file name says '" + backend + "'";
      r.library.reset();
      return r;
    }
    r.loaded = true;
    r.description = r.library->descriptor().description ? r.library->descriptor().description : "";
    return r;
  }
  std::string folders;
  for (const auto& dir : search_path) folders += (folders.empty() ? "" : ", ") + dir.string();
  r.error = "no plugin file " + file_name + " for backend '" + backend + "' in the search folders (" +
            (folders.empty() ? std::string("none") : folders) + ")";
  const auto near = near_miss_plugin_files(backend, search_path);
  if (!near.empty()) {
    r.error += "; near misses (the loader opens only " + file_name + "):";
    for (const auto& f : near) r.error += " " + f.string();
  }
  return r;
}

std::vector<PluginReport> scan_plugins(const std::vector<std::filesystem::path>& search_path) {
  std::vector<PluginReport> reports;
  for (const auto& dir : search_path) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (looks_like_plugin(entry.path()) && !entry.is_directory()) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      PluginReport r;
      r.file = file;
      r.search_dir = dir;
      try {
        r.library = PluginLibrary::open(file, dir);
        r.loaded = true;
        r.name = r.library->descriptor().name;
        r.description = r.library->descriptor().description ? r.library->descriptor().description : "";
      } catch (const PluginError& e) {
        r.error = e.what();
      }
      reports.push_back(std::move(r));
    }
  }
  return reports;
}

}  // namespace eyehand::rig
