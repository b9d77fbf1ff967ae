#include "rig/backend_registry.h"

#include "rig/plugin_api.h"

#include "rig/backends/dynamixel/dynamixel_backend.h"
#include "rig/backends/camera/camera_module.h"
#include "rig/backends/mock/mock_backend.h"
#include "rig/backends/ptu/ptu_backend.h"
#include "rig/backends/replay/replay_backend.h"
#include <stdexcept>

namespace eyehand::rig {
namespace {

// Filled by LinkedBackend objects during static initialisation; a function-local
// static, so it exists before the first of them runs, whatever the link order.
std::vector<BackendEntry>& linked_backends() {
  static std::vector<BackendEntry> entries;
  return entries;
}

}  // namespace

LinkedBackend::LinkedBackend(std::string name, std::string description, BackendFactory factory) {
  for (const BackendEntry& e : linked_backends()) {
    if (e.name == name) throw std::logic_error("two linked backends are named '" + name + "'");
  }
  linked_backends().push_back({std::move(name), std::move(description), "built-in", std::move(factory), nullptr});
}

std::vector<BackendEntry> BackendRegistry::builtins() {
  std::vector<BackendEntry> out;
  out.push_back({"mock", "first-order joint dynamics, synthetic stereo frames, injected faults", "built-in",
                 [](const BackendContext& c) { return make_mock_backend(c); }, nullptr});
  out.push_back({"replay", "plays a recording back (same observations, stamps and sequence numbers)", "built-in",
                 [](const BackendContext& c) { return make_replay_backend(c); }, nullptr});
  out.push_back({"ptu", "FLIR / Directed Perception PTU-D46/E46 pan-tilt unit, ASCII protocol over a serial port", "built-in",
                 [](const BackendContext& c) { return make_ptu_backend(c); }, nullptr});
  out.push_back({"dynamixel", "ROBOTIS Dynamixel X-series servos, Protocol 2.0 over a serial bus", "built-in",
                 [](const BackendContext& c) { return make_dynamixel_backend(c); }, nullptr});
  out.push_back({"opencv", "a stereo camera through OpenCV VideoCapture (devices, video files, image sequences), "
                 "calibrated and rectified", "built-in",
                 [](const BackendContext& c) { return opencv_camera_module().make_backend(c); }, nullptr});
  for (const BackendEntry& e : linked_backends()) out.push_back(e);
  return out;
}

BackendRegistry::BackendRegistry() : entries_(builtins()) {}

BackendRegistry::BackendRegistry(const std::vector<std::filesystem::path>& search_path) : entries_(builtins()) {
  reports_ = scan_plugins(search_path);
  add_plugins();
}

BackendRegistry::BackendRegistry(const std::vector<std::filesystem::path>& search_path,
                                 const std::vector<std::string>& backends)
    : entries_(builtins()) {
  for (const std::string& name : backends) {
    bool seen = find(name) != nullptr;
    for (const auto& r : reports_) seen |= r.name == name;
    if (!seen) reports_.push_back(load_named_plugin(name, search_path));
  }
  add_plugins();
}

void BackendRegistry::add_plugins() {
  for (auto& r : reports_) {
    if (!r.loaded) continue;
    if (const BackendEntry* e = find(r.name)) {
      r.loaded = false;
      r.error = "plugin '" + r.file.string() + "' names backend '" + r.name + "', already provided by " + e->origin;
      r.library.reset();
      continue;
    }
    entries_.push_back({r.name, r.description, r.file.string(), nullptr, r.library});
  }
}

const BackendEntry* BackendRegistry::find(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string BackendRegistry::known_names() const {
  std::string s;
  for (const auto& e : entries_) s += (s.empty() ? "" : ", ") + e.name;
  std::string failed;
  for (const auto& r : reports_) {
    if (!r.loaded) failed += "\n  not loaded: " + r.error;
  }
  return s + failed;
}

std::shared_ptr<Backend> BackendRegistry::create(const std::string& name, const BackendContext& context) const {
  const BackendEntry* e = find(name);
  if (!e) throw std::out_of_range("unknown backend '" + name + "'");
  return create_backend(*e, context);
}

std::shared_ptr<Backend> create_backend(const BackendEntry& entry, const BackendContext& context) {
  if (entry.factory) return std::shared_ptr<Backend>(entry.factory(context));
  std::shared_ptr<PluginLibrary> lib = entry.library;
  Backend* raw = lib->descriptor().create(context);
  if (!raw) throw std::runtime_error("plugin '" + lib->file().string() + "' returned no backend for '" + entry.name + "'");
  // The deleter holds the library: the backend's code stays mapped until it is gone.
  return std::shared_ptr<Backend>(raw, [lib](Backend* b) { delete b; });
}

}  // namespace eyehand::rig
