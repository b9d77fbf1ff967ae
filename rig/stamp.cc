#include "rig/stamp.h"

#include <cmath>
#include <stdexcept>

namespace eyehand::rig {

const char* clock_domain_name(ClockDomain domain) {
  switch (domain) {
    case ClockDomain::kSimulation: return "simulation";
    case ClockDomain::kHostSteady: return "host_steady";
    case ClockDomain::kDevice: return "device";
  }
  return "unknown";
}

ClockDomain clock_domain_from_name(const std::string& name) {
  if (name == "simulation") return ClockDomain::kSimulation;
  if (name == "host_steady") return ClockDomain::kHostSteady;
  if (name == "device") return ClockDomain::kDevice;
  throw std::invalid_argument("unknown clock domain '" + name + "'");
}

std::int64_t seconds_to_ns(double seconds) {
  // 9.2e9 s is just inside int64's 9.223e18 ns; llround past it is undefined.
  constexpr double kLimit = 9.2e9;
  if (!(std::abs(seconds) <= kLimit)) {
    throw std::out_of_range("time " + std::to_string(seconds) + " s is outside [-9.2e9, 9.2e9] s");
  }
  return static_cast<std::int64_t>(std::llround(seconds * 1e9));
}

}  // namespace eyehand::rig
