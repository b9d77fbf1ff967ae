#include "rig/rig_time.h"

#include <chrono>

namespace eyehand::rig {

SampleStamp RigTime::now() const {
  SampleStamp stamp;
  if (simulated_.load()) {
    stamp.time_ns = time_ns_.load();
    stamp.domain = ClockDomain::kSimulation;
  } else {
    stamp.time_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
    stamp.domain = ClockDomain::kHostSteady;
  }
  return stamp;
}

void RigTime::set_simulated(std::int64_t time_ns) {
  time_ns_.store(time_ns);
  simulated_.store(true);
}

void RigTime::follow_host() { simulated_.store(false); }

}  // namespace eyehand::rig
