// When an opencv camera's frames were exposed, and how far apart a pair's two frames are.
//
// A frame's stamp is, in order of preference: the producer's own stamp from a stamps
// file beside the stream (frame_stamps.h); the driver's buffer time (V4L2 stamps each
// buffer on CLOCK_MONOTONIC when the frame was captured, before it waited in the
// driver's queue); the time grab() returned, which is late by however long the frame
// waited. The difference between the grab and the stamp used is kept for the report,
// and so is every pair's left-right gap.
#pragma once

#include "rig/backends/common/duration_quantiles.h"

#include <cstdint>
#include <optional>
#include <string>

namespace eyehand::rig::camera {

enum class StampSource { kGrab, kDriver, kStampsFile };
const char* stamp_source_name(StampSource source);  // "grab", "driver", "stamps_file"

// A driver time is taken when it lies on the host's steady clock: at most this long
// before the grab (a frame older than that would have been dropped by any driver) and
// not after it. A driver stamping on another clock (CLOCK_REALTIME, a device counter)
// is years away and falls back to the grab time.
inline constexpr std::int64_t kMaxDriverLag_ns = 2'000'000'000;
inline constexpr std::int64_t kDriverAfterGrabSlack_ns = 1'000'000;  // two reads of one clock, 1 ms apart at worst

struct EyeStamp {
  std::int64_t ns = 0;        // the frame's stamp, host steady clock
  StampSource source = StampSource::kGrab;
  std::int64_t grab_lag_ns = 0;  // the grab's time minus the stamp's (0 for kGrab)
  bool driver_rejected = false;  // a driver time was given but is not on the steady clock
};

// The stamp of a frame grabbed at `grab_ns` with the driver's buffer time `driver_ns`.
EyeStamp eye_stamp(std::int64_t grab_ns, std::optional<std::int64_t> driver_ns);

// Running statistics over a camera's frames, in fixed memory.
class FrameTiming {
 public:
  void add_frame(const EyeStamp& stamp);
  // A stereo pair's left-right gap, and whether it exceeded max_pair_gap.
  void add_pair_gap(std::int64_t gap_ns, bool bad);

  std::uint64_t frames() const { return frames_; }  // images: a pair counts two
  std::uint64_t bad_pairs() const { return bad_pairs_; }
  // A JSON object: images, stamps per source, the grab-after-stamp lag and the pair
  // gap (median, p99, max, ms), pairs, bad pairs.
  std::string json() const;
  // One line for people: "240 images, 240 stamped by the driver, the grab 3.10 ms later ...".
  std::string summary() const;

 private:
  std::uint64_t frames_ = 0, by_source_[3] = {0, 0, 0}, driver_rejected_ = 0, pairs_ = 0, bad_pairs_ = 0;
  device::DurationQuantiles lag_, gap_;
};

}  // namespace eyehand::rig::camera
