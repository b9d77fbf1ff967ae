// The "ptu" backend: a FLIR / Directed Perception PTU-D46/E46 pan-tilt unit as a
// two-joint group (pan, then tilt). Rig file:
//
//   backends:
//     ptu: {port: /dev/ttyUSB1, baud: 9600, timeout: 0.25}
//   components:
//     head:
//       backend: ptu
//       joints:                          # pan first, then tilt
//         head_pan_joint:  {sign: 1, offset: 0.0, lower: -2.0, upper: 2.0, max_velocity: 1.0, acceleration: 2.0}
//         head_tilt_joint: {sign: 1, offset: 0.0}
//
// I/O runs on a thread (rig/backends/ptu/ptu_session.h); step() waits, up to the
// timeout, for a measurement taken after the tick's commands were written.
#pragma once

#include "rig/backend.h"

#include <memory>

namespace eyehand::rig {

// Throws ConfigError for a bad "backends: ptu:" section.
std::unique_ptr<Backend> make_ptu_backend(const BackendContext& context);

}  // namespace eyehand::rig
