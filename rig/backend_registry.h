// The backends a rig can use: the built-in ones (mock, replay), the ones linked into the
// program (sim, device backends: each registers itself with a LinkedBackend), and the
// plugins found on the search path.
#pragma once

#include "rig/backend.h"
#include "rig/plugin_loader.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace eyehand::rig {

using BackendFactory = std::function<std::unique_ptr<Backend>(const BackendContext&)>;

struct BackendEntry {
  std::string name;
  std::string description;
  std::string origin;  // "built-in" or the plugin file
  BackendFactory factory;                  // built-in
  std::shared_ptr<PluginLibrary> library;  // plugin
};

class BackendRegistry {
 public:
  // Built-ins only.
  BackendRegistry();
  // Built-ins, then every plugin loadable from `search_path` (see plugin_search_path),
  // for listing. A plugin whose name is already taken is reported as not loaded.
  explicit BackendRegistry(const std::vector<std::filesystem::path>& search_path);
  // Built-ins, then the plugins of those `backends` that are not built in: only the
  // file libeyehand_<name>_plugin.so of each (load_named_plugin), so a broken or
  // foreign library elsewhere in the folders is never opened.
  BackendRegistry(const std::vector<std::filesystem::path>& search_path, const std::vector<std::string>& backends);

  const std::vector<BackendEntry>& entries() const { return entries_; }
  const std::vector<PluginReport>& plugin_reports() const { return reports_; }
  const BackendEntry* find(const std::string& name) const;
  // "mock, replay, sim; plugins: ..." for error messages.
  std::string known_names() const;

  // Creates a backend. The returned pointer keeps its plugin library loaded.
  // Throws ConfigError / std::runtime_error from the backend; std::out_of_range for an
  // unknown name.
  std::shared_ptr<Backend> create(const std::string& name, const BackendContext& context) const;

  // The built-in backends and those linked in (name, description, factory).
  static std::vector<BackendEntry> builtins();

 private:
  void add_plugins();
  std::vector<BackendEntry> entries_;
  std::vector<PluginReport> reports_;
};

// Creates a backend from its entry (what BackendRegistry::create does, on a copy of the
// entry, for a caller that creates it on another thread). Throws as create does.
std::shared_ptr<Backend> create_backend(const BackendEntry& entry, const BackendContext& context);

// A backend library linked into the program registers itself with one static object:
//   static const rig::LinkedBackend kSim{"sim", "...", make_sim_backend};
// so eyehand_rig needs no dependency on the simulator (or on any device library). Such
// a library is an OBJECT library in CMake, so its registration is never dropped by the
// linker. Throws std::logic_error when two linked backends share a name.
struct LinkedBackend {
  LinkedBackend(std::string name, std::string description, BackendFactory factory);
};

}  // namespace eyehand::rig
