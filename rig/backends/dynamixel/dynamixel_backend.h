// The "dynamixel" backend: joint groups of ROBOTIS X-series servos on one
// Protocol 2.0 bus. Rig file:
//
//   backends:
//     dynamixel: {port: /dev/ttyUSB0, baud: 1000000, timeout: 0.05, retries: 1}
//   components:
//     arm:
//       backend: dynamixel
//       joints:                      # in the group's order
//         arm_joint_1: {id: 1, sign: 1, offset: 0.0, gear_ratio: 1.0, lower: -2.5, upper: 2.5, max_velocity: 1.5}
//
// Every joint group on the bus is served by one SYNC WRITE of goal positions and one
// SYNC READ of present velocity and position per tick (in step()), stamped at the
// midpoint of the read's round trip on the host's steady clock.
#pragma once

#include "rig/backend.h"

#include <memory>

namespace eyehand::rig {

// Throws ConfigError for a bad "backends: dynamixel:" section.
std::unique_ptr<Backend> make_dynamixel_backend(const BackendContext& context);

}  // namespace eyehand::rig
