#include "rig/backends/camera/frame_timing.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>

namespace eyehand::rig::camera {

const char* stamp_source_name(StampSource source) {
  switch (source) {
    case StampSource::kGrab: return "grab";
    case StampSource::kDriver: return "driver";
    case StampSource::kStampsFile: return "stamps_file";
  }
  return "?";
}

EyeStamp eye_stamp(std::int64_t grab_ns, std::optional<std::int64_t> driver_ns) {
  EyeStamp s;
  s.ns = grab_ns;
  if (!driver_ns) return s;
  const std::int64_t lag = grab_ns - *driver_ns;
  if (lag < -kDriverAfterGrabSlack_ns || lag > kMaxDriverLag_ns) {
    s.driver_rejected = true;
    return s;
  }
  s.ns = std::min(*driver_ns, grab_ns);
  s.source = StampSource::kDriver;
  s.grab_lag_ns = grab_ns - s.ns;
  return s;
}

void FrameTiming::add_frame(const EyeStamp& stamp) {
  ++frames_;
  ++by_source_[static_cast<int>(stamp.source)];
  if (stamp.driver_rejected) ++driver_rejected_;
  if (stamp.source != StampSource::kGrab) lag_.add(static_cast<double>(stamp.grab_lag_ns) * 1e-9);
}

void FrameTiming::add_pair_gap(std::int64_t gap_ns, bool bad) {
  ++pairs_;
  if (bad) ++bad_pairs_;
  gap_.add(static_cast<double>(gap_ns) * 1e-9);
}

namespace {
nlohmann::ordered_json quantiles_ms(const device::DurationQuantiles& q) {
  return {{"median", q.quantile(0.5) * 1e3}, {"p99", q.quantile(0.99) * 1e3}, {"max", q.max() * 1e3}};
}
}  // namespace

std::string FrameTiming::json() const {
  nlohmann::ordered_json j;
  j["images"] = frames_;
  j["stamped_by"] = {{"grab", by_source_[0]}, {"driver", by_source_[1]}, {"stamps_file", by_source_[2]}};
  j["driver_stamps_not_on_the_steady_clock"] = driver_rejected_;
  j["grab_after_stamp_ms"] = quantiles_ms(lag_);
  j["pairs"] = pairs_;
  j["pair_gap_ms"] = quantiles_ms(gap_);
  j["bad_pairs"] = bad_pairs_;
  return j.dump();
}

std::string FrameTiming::summary() const {
  char line[512];
  const std::uint64_t stamped = by_source_[1] + by_source_[2];
  int n = std::snprintf(line, sizeof line, "%llu images", static_cast<unsigned long long>(frames_));
  if (stamped) {
    n += std::snprintf(line + n, sizeof line - n, ", %llu stamped by the %s, the grab %.2f ms later (median; max %.2f)",
                       static_cast<unsigned long long>(stamped), by_source_[1] ? "driver" : "stamps file",
                       lag_.quantile(0.5) * 1e3, lag_.max() * 1e3);
  }
  if (by_source_[0]) {
    n += std::snprintf(line + n, sizeof line - n, ", %llu stamped when grabbed%s", static_cast<unsigned long long>(by_source_[0]),
                       driver_rejected_ ? " (the driver's times are not on the steady clock)" : "");
  }
  if (pairs_) {
    std::snprintf(line + n, sizeof line - n, "; left-right gap %.2f ms median, %.2f ms max, %llu pairs over max_pair_gap",
                  gap_.quantile(0.5) * 1e3, gap_.max() * 1e3, static_cast<unsigned long long>(bad_pairs_));
  }
  return line;
}

}  // namespace eyehand::rig::camera
