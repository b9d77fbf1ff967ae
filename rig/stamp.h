// Time stamps of samples. Every joint state and every stereo frame carries one.
#pragma once

#include <cstdint>
#include <string>

namespace eyehand::rig {

// Which clock a stamp was read from. Stamps of different domains are not comparable.
enum class ClockDomain {
  kSimulation,  // simulated time since the backend was configured
  kHostSteady,  // the host's std::chrono::steady_clock
  kDevice,      // a device's own clock (hardware that stamps its samples): SampleStamp::device says whose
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
  // kDevice only: which device's clock ("ptu /dev/ttyUSB1"): two devices' clocks are
  // as unrelated as two domains. Empty for the shared clocks.
  std::string device;

  double seconds() const { return static_cast<double>(time_ns) * 1e-9; }
  friend bool operator==(const SampleStamp&, const SampleStamp&) = default;
};

// True when the two stamps were read from one clock: the same domain, and for
// kDevice the same device.
bool same_clock(const SampleStamp& a, const SampleStamp& b);
// "simulation", "host_steady", or "device 'ptu /dev/ttyUSB1'", for messages.
std::string clock_name(const SampleStamp& stamp);
// "" when the stamp is usable, else why not: a kDevice stamp that names no device, a
// device name that is not one printable line without commas or quotes (it goes into
// recordings' CSV cells), or a device named on a shared clock. `what` names the
// stamp's owner in the message.
std::string check_stamp(const SampleStamp& stamp, const std::string& what);

// Converts seconds to the nearest nanosecond. Throws std::out_of_range for a value
// that is not finite or lies past +-9.2e9 s (what an int64 of nanoseconds holds).
std::int64_t seconds_to_ns(double seconds);

}  // namespace eyehand::rig
