// libFuzzer target: a rig description (rig/rig_config.h) through parsing and the parameter
// checks of the built-in backends, as Rig::configure runs them up to the point where devices
// would open.
//
// For each component the backend it names is created from the registry's built-ins and asked
// for the component, which parses and checks its section (mock, ptu, dynamixel). Nothing is
// opened: only mock joint groups are configured and stepped (cheap, in memory); device
// components stop before configure (it opens the port the file names), the mock camera before
// configure (an image of up to 16384 x 16384 pixels), and the replay backend is not created
// (it reads the recording the file names; fuzz_recording covers recordings), nor plugins
// loaded from the file's plugin_path. The sim backend is not linked.
//
// Contract checked: every failure is a std::runtime_error (ConfigError) whose message starts
// with the label; a description that parses validates; mock joint states after a few ticks have
// the spec's size. Anything else - a crash, a sanitizer report, another exception - is a finding.
#include "rig/backend_contexts.h"
#include "rig/backend_registry.h"
#include "rig/rig_config.h"
#include "tests/fuzz/finding.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using eyehand::fuzz::finding;

namespace fs = std::filesystem;
using namespace eyehand::rig;

constexpr const char* kLabel = "fuzz-input.yaml";

void exercise(const RigConfig& cfg) {
  cfg.validate();
  const BackendRegistry registry;  // built-ins only
  std::vector<std::pair<std::string, std::shared_ptr<Backend>>> backends;
  std::vector<std::unique_ptr<JointGroup>> groups;
  std::vector<std::unique_ptr<StereoCamera>> cameras;
  std::vector<Backend*> mock_backends;
  for (const ComponentConfig& c : cfg.components) {
    if (c.backend == "replay" || !registry.find(c.backend)) continue;
    std::shared_ptr<Backend> backend;
    for (const auto& [name, b] : backends) {
      if (name == c.backend) backend = b;
    }
    if (!backend) {
      backend = registry.create(c.backend, make_backend_context(cfg, c.backend));
      backends.emplace_back(c.backend, backend);
      if (c.backend == "mock") mock_backends.push_back(backend.get());
    }
    const ComponentContext ctx = make_component_context(cfg, c);
    if (c.kind == ComponentKind::kJointGroup) {
      auto g = backend->make_joint_group(ctx);
      if (!g) finding("a backend made no joint group", c.name);
      if (c.backend == "mock") {
        g->configure();
        g->activate();
      }
      groups.push_back(std::move(g));
    } else if (c.kind == ComponentKind::kCamera) {
      if (!backend->make_camera(ctx)) finding("a backend made no mono camera", c.name);
    } else {
      auto camera = backend->make_stereo_camera(ctx);
      if (!camera) finding("a backend made no camera", c.name);
      cameras.push_back(std::move(camera));
    }
  }
  for (int tick = 0; tick < 3; ++tick) {
    for (Backend* b : mock_backends) (void)b->step();
    for (auto& g : groups) {
      if (!g->is_active()) continue;
      JointGroupState state;
      (void)g->read(state);
      if (state.position.size() != g->spec().size()) finding("a mock joint state of another size than its spec", g->name());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path base_dir = fs::temp_directory_path() / "eyehand_fuzz_rig_yaml_absent";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    exercise(parse_rig_config(text, kLabel, base_dir));
  } catch (const std::runtime_error& e) {
    if (std::string_view(e.what()).substr(0, std::string_view(kLabel).size() + 1) != std::string(kLabel) + ":")
      finding("error message does not start with the label:", e.what());
  } catch (const std::exception& e) {
    finding("undocumented exception:", e.what());
  }
  return 0;
}
