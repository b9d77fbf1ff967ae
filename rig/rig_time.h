// The rig's clock as the rig keeps it (rig/rig_clock.h): simulated time published by the rig
// once per tick when a simulated backend gives it its clock, the host's steady clock
// otherwise. Atomic, since a backend may read it from a thread of its own.
#pragma once

#include "rig/rig_clock.h"

#include <atomic>
#include <cstdint>

namespace eyehand::rig {

class RigTime final : public RigClock {
 public:
  SampleStamp now() const override;
  // From now on now() is simulated time `time_ns`.
  void set_simulated(std::int64_t time_ns);
  // From now on now() is the host's steady clock.
  void follow_host();
  bool simulated() const { return simulated_.load(); }

 private:
  std::atomic<bool> simulated_{false};
  std::atomic<std::int64_t> time_ns_{0};
};

}  // namespace eyehand::rig
