// A simulated clock: only simulated backends have one. Rig::step() steps it; a
// protocol reads now() and never steps the clock itself (that would bypass
// recording).
#pragma once

#include "rig/status.h"

#include <cstdint>

namespace eyehand::rig {

class SimClock {
 public:
  virtual ~SimClock() = default;
  // Advances one control tick (physics for tick_seconds()). kDeviceError when the
  // simulation cannot continue; kEndOfStream when a recording is over.
  virtual Status step() = 0;
  // Simulated time since configure, ns.
  virtual std::int64_t now_ns() const = 0;
  // Length of one step, s.
  virtual double tick_seconds() const = 0;
};

}  // namespace eyehand::rig
