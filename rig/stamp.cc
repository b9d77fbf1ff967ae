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

bool same_clock(const SampleStamp& a, const SampleStamp& b) {
  return a.domain == b.domain && (a.domain != ClockDomain::kDevice || a.device == b.device);
}

std::string clock_name(const SampleStamp& stamp) {
  if (stamp.domain == ClockDomain::kDevice) return "device '" + stamp.device + "'";
  return clock_domain_name(stamp.domain);
}

std::string check_stamp(const SampleStamp& stamp, const std::string& what) {
  if (stamp.domain != ClockDomain::kDevice) {
    if (!stamp.device.empty()) return what + ": a " + clock_domain_name(stamp.domain) + " stamp names device '" + stamp.device + "'";
    return "";
  }
  if (stamp.device.empty()) return what + ": a device-clock stamp must name its device (SampleStamp::device)";
  for (const char c : stamp.device) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == ',' || c == '"') {
      return what + ": device name '" + stamp.device + "' must be one printable line without commas or quotes";
    }
  }
  return "";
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
