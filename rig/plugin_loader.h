// Finding and loading backend plugins: the plugin of backend NAME is the shared
// library libeyehand_NAME_plugin.so, looked for in the folders of a search path (the
// rig file's plugin_path, then the colon-separated EYEHAND_PLUGIN_PATH environment
// variable, then the lib folder beside the program).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

// Defined in rig/plugin_api.h, which only the files that look inside include: the
// build fingerprint it pulls in changes with every interface header.
extern "C" {
struct EyehandRigPluginV1;
struct EyehandRigBuildFingerprint;
}

namespace eyehand::rig {

// A plugin that cannot be used. what() names the file, the search folder and why.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An open plugin library (RAII over dlopen/dlclose). Held through shared_ptr by every
// backend created from it, so the code stays mapped while its objects live.
class PluginLibrary {
 public:
  // Opens `file` (found in `search_dir`, "" when given directly), looks up the entry
  // point and checks the ABI version and the build fingerprint. Throws PluginError
  // naming the file, the folder and the dlerror() text, the missing symbol, both ABI
  // versions, or each fingerprint part that differs with both values.
  static std::shared_ptr<PluginLibrary> open(const std::filesystem::path& file,
                                             const std::filesystem::path& search_dir = {});
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::filesystem::path& file() const { return file_; }
  const EyehandRigPluginV1& descriptor() const { return *descriptor_; }

 private:
  PluginLibrary(void* handle, std::filesystem::path file, const EyehandRigPluginV1* descriptor)
      : handle_(handle), file_(std::move(file)), descriptor_(descriptor) {}
  void* handle_;
  std::filesystem::path file_;
  const EyehandRigPluginV1* descriptor_;
};

// What a scan found for one file.
struct PluginReport {
  std::filesystem::path file;
  std::filesystem::path search_dir;
  bool loaded = false;
  std::string name;         // backend name, when loaded
  std::string description;  // when loaded
  std::string error;        // why not, when not loaded
  std::shared_ptr<PluginLibrary> library;  // when loaded
};

// How this program was built (EYEHAND_RIG_BUILD_FINGERPRINT in the loader's own
// translation unit), and a plugin's differences from it: "OpenCV: plugin '4.5.1',
// this program '4.6.0'; ..." ("" when they match).
const EyehandRigBuildFingerprint& program_build_fingerprint();
std::string fingerprint_differences(const EyehandRigBuildFingerprint& plugin);
// One "part: value" line per part.
std::string describe_fingerprint(const EyehandRigBuildFingerprint& fingerprint);

// The folders searched, in order: `configured` (relative ones as given), then each
// entry of EYEHAND_PLUGIN_PATH, then the lib folder beside the running program
// (<dir of the executable>/../lib, where the build puts the in-tree plugins).
// Folders that do not exist are kept (the scan says so).
std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::filesystem::path>& configured);
// True for file names a scan considers: libeyehand_*_plugin.so (optionally .so.N).
bool looks_like_plugin(const std::filesystem::path& file);
// Loads every plugin file found in the folders, in folder order then name order
// (for listing them: a rig loads only the plugins it names). Never throws for a bad
// plugin: its report says why.
std::vector<PluginReport> scan_plugins(const std::vector<std::filesystem::path>& search_path);

// The file the plugin of `backend` is loaded from: libeyehand_<backend>_plugin.so.
std::string plugin_file_name(const std::string& backend);
// Files in the folders that look like a misnamed plugin of `backend`: within three
// edits of plugin_file_name(backend), or starting with libeyehand_<backend>
// (libeyehand_ptu_plugin.so.1, libeyehand_ptu.so).
std::vector<std::filesystem::path> near_miss_plugin_files(const std::string& backend,
                                                          const std::vector<std::filesystem::path>& search_path);
// Loads the plugin of `backend` from the first folder that has its file; the plugin
// must call itself `backend`. Never throws: when no folder has the file, the report
// lists the folders and the near misses.
PluginReport load_named_plugin(const std::string& backend, const std::vector<std::filesystem::path>& search_path);

}  // namespace eyehand::rig
