#include "rig/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <system_error>

namespace eyehand::rig {

namespace {
std::string where(const std::filesystem::path& file, const std::filesystem::path& dir) {
  std::string s = "plugin '" + file.string() + "'";
  if (!dir.empty()) s += " (found in search folder '" + dir.string() + "')";
  return s;
}
}  // namespace

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::filesystem::path& file,
                                                   const std::filesystem::path& search_dir) {
  dlerror();
  // RTLD_LOCAL: two plugins may define the same internal symbols without clashing.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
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
