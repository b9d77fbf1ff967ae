// Following the moving hand with the head: the arm runs the stage-1 training motion
// while fixation keeps the hand LED on the cyclopean axis. Gives the per-tick tracking
// error series (for the vision-in-the-loop tests and `eyehand track`), its CSV and plot,
// and stereo frames with the detections drawn on them.
#pragma once

#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/trajectories.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace eyehand::protocols {

// The experiments' hand-eye settings: everything the rig's roles give (joints, home,
// markers, signs) is filled in by the HandEyeLoop; defaults otherwise.
HandEyeConfig experiment_hand_eye_config();

struct TrackingConfig {
  int ticks = 750;         // recorded ticks of the motion (30 s at 25 Hz)
  int warmup_ticks = 100;  // at most: the arm to the motion's start and the head onto the hand
  // Joint pair (rad) where the motion starts; none: the rig's roles' stage-1 start.
  std::optional<Eigen::Vector2d> start;
  // Head posture (pan, tilt), rad, commanded before the warm-up so that the hand at
  // `start` is in view; none: the roles' gaze start.
  std::optional<Eigen::Vector2d> start_head;
  // The motion; its range is the roles' stage-1 range unless `own_range`.
  Stage1MotionConfig motion;
  bool own_range = false;
  std::uint64_t seed = 1;  // the motion's random joint-1 speeds
  // Throws std::invalid_argument naming the field (non-positive ticks, negative
  // warmup_ticks, a non-finite or out-of-range start, a bad motion).
  void validate() const;
  // This config with what it leaves open taken from the roles.
  TrackingConfig with_roles(const RigRoles& roles) const;
};

// One recorded tick. Pixels are px, angles rad.
struct TrackingSample {
  long tick = 0;          // index in the recorded run, from 0
  double stamp_s = 0.0;   // frame time (s)
  bool status_ok = true;  // the rig's step/observe status was ok
  bool seen_left = false, seen_right = false;  // the hand LED in each eye
  // Norm of the hand LED's cyclopean image position (mean of both eyes, centre-relative):
  // the fixation error. NaN when the LED is not seen by both eyes.
  double error_px = std::numeric_limits<double>::quiet_NaN();
  bool fixated = false;    // the fixation error was within the tolerance
  double pan_rad = 0.0, tilt_rad = 0.0;  // measured head posture
  Eigen::Vector2d arm{0, 0};             // measured experiment joints
};

struct TrackingSummary {
  long ticks = 0;          // recorded ticks
  long lost_ticks = 0;     // ticks where the hand LED was not seen by both eyes
  double rms_error_px = std::numeric_limits<double>::quiet_NaN();  // over the seen ticks
  double max_error_px = std::numeric_limits<double>::quiet_NaN();
  bool warmup_fixated = false;  // the head had the hand fixated when recording began
  int warmup_ticks = 0;         // ticks the warm-up took
  long longest_lost_ticks = 0;  // the longest run of consecutive ticks without the hand
  long implausible = 0;         // detections rejected as no marker (vision/led_plausibility.h)
  // Whether the hand was fixated (seen by both eyes and within the fixation tolerance) on
  // any recorded tick.
  bool ever_fixated = false;
};

struct TrackingRun {
  std::vector<TrackingSample> samples;
  TrackingSummary summary;
};

// Called after every recorded tick with its sample, the tick's view and what the rig
// observed (frame images valid only during the call).
using TrackingTickHook = std::function<void(const TrackingSample&, const TickView&, const rig::Observation&)>;
// Called with (done, total) recorded ticks; may be empty.
using TrackingProgress = std::function<void(long done, long total)>;

// Runs the warm-up and then `config.ticks` ticks of the stage-1 motion with the head
// following the hand LED. The loop is left following the red LED. Throws
// std::invalid_argument from config.validate(); device problems are per-sample statuses.
TrackingRun run_tracking(HandEyeLoop& loop, const TrackingConfig& config, const TrackingTickHook& on_tick = {},
                         const TrackingProgress& progress = {});

// Error statistics of a series of samples (warm-up fields left at their defaults).
TrackingSummary summarize_tracking(const std::vector<TrackingSample>& samples);

// tick,stamp_s,error_px,seen_left,seen_right,status_ok,pan_deg,tilt_deg,joint0_deg,joint1_deg
// (error empty when not seen). Throws std::runtime_error naming the file when it cannot
// be written.
void write_tracking_csv(const TrackingRun& run, const std::filesystem::path& csv);

// Tracking error (px) against time (s), with the lost ticks marked, via gnuplot. Throws
// as save_png (tools/protocols/plot.h).
void save_tracking_plot(const TrackingRun& run, const std::filesystem::path& png);

// The left and right images side by side (left on the left) with both LEDs' detections
// and the image centres drawn. Throws std::invalid_argument unless both images are
// non-empty CV_8UC3 of the same size.
cv::Mat stereo_overlay(const rig::StereoFrame& frame, const TickView& view, const vision::StereoGeometry& camera);

}  // namespace eyehand::protocols
