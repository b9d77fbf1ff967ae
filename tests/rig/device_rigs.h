// Rig descriptions for the serial backends, each served by an emulator of its
// device that lives as long as the test process (or the returned object).
#pragma once

#include "rig/emulators/dynamixel_emulator.h"
#include "rig/emulators/ptu_emulator.h"

#include <memory>
#include <string>
#include <vector>

namespace eyehand::rig::testing {

inline std::unique_ptr<emulators::SerialEmulator> make_test_ptu(unsigned baud, std::uint64_t seed = 11) {
  return emulators::make_ptu_emulator(emulators::PtuConfig{}, {baud, seed, {}});
}

// Nine servos: IDs 1-7 an arm, 8-9 a head, each starting somewhere else.
inline std::unique_ptr<emulators::SerialEmulator> make_test_dynamixel_chain(std::uint64_t seed = 12) {
  std::vector<emulators::DynamixelServoConfig> servos;
  for (std::uint8_t id = 1; id <= 9; ++id) {
    emulators::DynamixelServoConfig c;
    c.id = id;
    c.initial_position = 2048 + 60 * (id - 5);
    c.return_delay = 0;  // as a lab sets them up (docs/hardware.md, "Bringing up real hardware")
    servos.push_back(c);
  }
  return emulators::make_dynamixel_emulator(servos, {1000000, seed, {}});
}

inline std::string ptu_rig_yaml(const std::string& port, unsigned baud, double timeout = 0.25, double tick = 0.04) {
  return "name: test-ptu\nseed: 5\ntick: " + std::to_string(tick) + "\nbackends:\n  ptu: {port: \"" + port + "\", baud: " + std::to_string(baud) +
         ", timeout: " + std::to_string(timeout) +
         "}\ncomponents:\n  head:\n    backend: ptu\n    joints:\n      head_pan_joint: {}\n"
         "      head_tilt_joint: {sign: -1}\n";
}

// `backend_keys`: more keys of the dynamixel section (", rearm: true").
inline std::string dynamixel_rig_yaml(const std::string& port, double timeout = 0.05, double tick = 0.04, const std::string& backend_keys = "") {
  std::string y = "name: test-dynamixel\nseed: 6\ntick: " + std::to_string(tick) + "\nbackends:\n  dynamixel: {port: \"" + port +
                  "\", baud: 1000000, timeout: " + std::to_string(timeout) + backend_keys +
                  "}\ncomponents:\n  arm:\n    backend: dynamixel\n    joints:\n";
  for (int i = 1; i <= 7; ++i) {
    y += "      arm_joint_" + std::to_string(i) + ": {id: " + std::to_string(i) + (i == 3 ? ", sign: -1, offset: 0.1" : "") +
         (i == 4 ? ", gear_ratio: 2.0" : "") + "}\n";
  }
  y += "  head:\n    backend: dynamixel\n    joints:\n      head_pan_joint: {id: 8, lower: -1.5, upper: 1.5}\n"
       "      head_tilt_joint: {id: 9, sign: -1, max_velocity: 2.0}\n";
  return y;
}

// The emulators behind the capability suites, one of each per test process.
inline emulators::SerialEmulator& shared_ptu(unsigned baud) {
  static auto fast = make_test_ptu(115200);
  static auto slow = make_test_ptu(9600);
  return baud == 9600 ? *slow : *fast;
}
inline emulators::SerialEmulator& shared_dynamixel_chain() {
  static auto chain = make_test_dynamixel_chain();
  return *chain;
}

}  // namespace eyehand::rig::testing
