// Time stamps of samples. Every joint state and every stereo frame carries one.
#pragma once

#include <cstdint>
#include <string>

namespace eyehand::rig {

// Which clock a stamp was read from. Stamps of different domains are not comparable.
enum class ClockDomain {
  kSimulation,  // simulated time since the backend was configured
  kHostSteady,  // the host's std::chrono::steady_clock
  kDevice,      // the device's own clock (hardware that stamps its samples)
};

const char* clock_domain_name(ClockDomain domain);
// Throws std::invalid_argument naming the text.
ClockDomain clock_domain_from_name(const std::string& name);

struct SampleStamp {
  std::int64_t time_ns = 0;  // measurement time in `domain`, nanoseconds (exact: no drift over long runs)
  ClockDomain domain = ClockDomain::kSimulation;
  // Per-source counter of distinct samples. A repeated (stale or duplicated) sample
  // repeats its sequence number, so a reader can always tell.
  std::uint64_t sequence = 0;

  double seconds() const { return static_cast<double>(time_ns) * 1e-9; }
  friend bool operator==(const SampleStamp&, const SampleStamp&) = default;
};

// Converts seconds to the nearest nanosecond. Throws std::out_of_range for a value
// that is not finite or lies past +-9.2e9 s (what an int64 of nanoseconds holds).
std::int64_t seconds_to_ns(double seconds);

}  // namespace eyehand::rig
