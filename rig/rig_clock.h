// The rig's clock as a backend sees it (BackendContext::clock). A device that stamps its
// samples on the host stamps them with this instead, so that they pair with the rig's
// frames: on a rig whose clock is a simulator's (hardware in the loop) that is simulated
// time, which the host's steady clock never matches.
#pragma once

#include "rig/stamp.h"

namespace eyehand::rig {

class RigClock {
 public:
  virtual ~RigClock() = default;
  // The instant of the rig's current tick: during a tick's step() and after it, the
  // simulated time that tick ends at (domain kSimulation) when a simulated backend gives
  // the rig its clock; otherwise the host's steady clock now (kHostSteady). Sequence 0,
  // no device. Safe from any thread.
  virtual SampleStamp now() const = 0;
};

}  // namespace eyehand::rig
