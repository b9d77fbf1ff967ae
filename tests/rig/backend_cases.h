// The backends every capability suite runs against.
#pragma once

#include "tests/rig/device_rigs.h"
#include "tests/rig/rig_test_support.h"

#include <vector>

namespace eyehand::rig::testing {

// One backend as the contract suites see it. A driver author adds a case with the
// joint groups their rig file declares; nothing in the suites assumes a layout.
struct BackendCase {
  std::string name;
  std::function<RigConfig()> make;
  bool follows_commands = true;  // false for replay: commands change nothing
  // The joint groups the rig declares and their sizes (0: any size).
  std::vector<std::pair<std::string, std::size_t>> groups{{"arm", 7}, {"head", 2}, {"gripper", 0}};
  std::string moving_group = "head";  // the group the motion tests command
  bool deterministic = true;  // same observations on every run (false: real clocks, real devices)
};

inline std::ostream& operator<<(std::ostream& os, const BackendCase& c) { return os << c.name; }

// A recording of a scripted mock run, made once per test process.
inline const std::filesystem::path& mock_recording() {
  static TempDir dir("replay_source");
  static const std::filesystem::path rec = [] {
    const std::filesystem::path p = dir.path() / "recording";
    Rig rig(config_from_text(mock_rig_yaml()));
    rig.record_to(p);
    rig.activate();
    run_and_hash(rig, 40);
    rig.cleanup();
    return p;
  }();
  return rec;
}

inline std::string sim_rig_yaml(int width = 160, int height = 120) {
  const double f = 686.2 * width / 640.0;
  return std::string("name: test-sim\nseed: 3\ntick: 0.04\nbackends:\n  sim:\n    urdf: \"") + EYEHAND_ASSETS_DIR +
         "/urdf/eyehand_rig.urdf\"\ncomponents:\n  arm: {backend: sim}\n  head: {backend: sim}\n"
         "  gripper: {backend: sim}\n  stereo: {backend: sim, width: " + std::to_string(width) +
         ", height: " + std::to_string(height) + ", fx: " + std::to_string(f) + ", fy: " + std::to_string(f) +
         ", cx: " + std::to_string((width - 1) / 2.0) + ", cy: " + std::to_string((height - 1) / 2.0) + "}\n";
}

inline std::vector<BackendCase> all_backend_cases() {
  std::vector<BackendCase> cases;
  cases.push_back({"mock", [] { return config_from_text(mock_rig_yaml()); }, true, {{"arm", 7}, {"head", 2}, {"gripper", 0}}});
  cases.push_back({"mock_plugin",
                   [] {
                     return config_from_text(mock_rig_yaml("loaded_mock", std::string("plugin_path: [\"") +
                                                                              EYEHAND_PLUGIN_DIR + "\"]\n"));
                   },
                   true});
  cases.push_back({"replay", [] { return replay_rig_config(mock_recording()); }, false});
  cases.push_back({"sim", [] { return config_from_text(sim_rig_yaml()); }, true});
  // The serial backends through their emulators (real protocol over a pseudo-terminal).
  for (unsigned baud : {115200u, 9600u}) {
    cases.push_back({"ptu_" + std::to_string(baud),
                     [baud] { return config_from_text(ptu_rig_yaml(shared_ptu(baud).device_path().string(), baud)); },
                     true, {{"head", 2}}, "head", false});
  }
  cases.push_back({"dynamixel", [] { return config_from_text(dynamixel_rig_yaml(shared_dynamixel_chain().device_path().string(), 0.2)); },
                   true, {{"arm", 7}, {"head", 2}}, "head", false});
  return cases;
}

inline std::string case_name(const ::testing::TestParamInfo<BackendCase>& info) { return info.param.name; }

}  // namespace eyehand::rig::testing
