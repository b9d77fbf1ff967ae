#include "tools/protocols/tracking.h"
#include "tools/protocols/require.h"

#include "model/core/atomic_file.h"
#include "tools/protocols/plot.h"
#include "vision/overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace eyehand::protocols {
namespace {

constexpr int kFixatedHold = 3;        // consecutive fixated ticks that end the warm-up

double degrees(double rad) { return rad * 180.0 / M_PI; }

TrackingSample sample_of(const TickView& view, long tick, const vision::StereoGeometry& camera) {
  TrackingSample s;
  s.tick = tick;
  s.stamp_s = view.stamp_s;
  s.status_ok = view.status.is_ok();
  s.seen_left = view.red.left.seen;
  s.seen_right = view.red.right.seen;
  // From the detections themselves, not from the fixation command: the error exists
  // even when triangulation refuses the pair (non-positive disparity).
  if (view.red.seen_by_both())
    s.error_px = vision::cyclopean_position(camera, view.red.left.pixel, view.red.right.pixel).norm();
  s.pan_rad = view.head[0];
  s.tilt_rad = view.head[1];
  s.arm = view.arm;
  return s;
}

}  // namespace

HandEyeConfig experiment_hand_eye_config() { return HandEyeConfig{}; }

void TrackingConfig::validate() const {
  require(ticks > 0, "tracking: ticks must be positive, got " + std::to_string(ticks));
  require(warmup_ticks >= 0, "tracking: warmup_ticks must not be negative, got " + std::to_string(warmup_ticks));
  require(!start || start->allFinite(), "tracking: start must be finite");
  require(!start_head || start_head->allFinite(), "tracking: start_head must be finite");
  motion.validate();
  if (start)
    require((start->array() >= motion.lower.array()).all() && (start->array() <= motion.upper.array()).all(),
            "tracking: start (" + std::to_string(degrees((*start)[0])) + ", " + std::to_string(degrees((*start)[1])) +
                ") deg is outside the motion's range");
}

TrackingConfig TrackingConfig::with_roles(const RigRoles& roles) const {
  TrackingConfig c = *this;
  if (!c.own_range) {
    c.motion.lower = roles.stage1.lower;
    c.motion.upper = roles.stage1.upper;
  }
  if (!c.start) c.start = roles.stage1_start;
  if (!c.start_head) c.start_head = roles.gaze_start;
  return c;
}

TrackingSummary summarize_tracking(const std::vector<TrackingSample>& samples) {
  TrackingSummary summary;
  summary.ticks = static_cast<long>(samples.size());
  double sum_sq = 0.0, max_error = 0.0;
  long seen = 0, lost_run = 0;
  for (const TrackingSample& s : samples) {
    summary.ever_fixated = summary.ever_fixated || s.fixated;
    if (!std::isfinite(s.error_px)) {
      ++summary.lost_ticks;
      summary.longest_lost_ticks = std::max(summary.longest_lost_ticks, ++lost_run);
      continue;
    }
    lost_run = 0;
    sum_sq += s.error_px * s.error_px;
    max_error = std::max(max_error, s.error_px);
    ++seen;
  }
  if (seen > 0) {
    summary.rms_error_px = std::sqrt(sum_sq / seen);
    summary.max_error_px = max_error;
  }
  return summary;
}

TrackingRun run_tracking(HandEyeLoop& loop, const TrackingConfig& given, const TrackingTickHook& on_tick,
                         const TrackingProgress& progress) {
  const TrackingConfig config = given.with_roles(loop.roles());
  config.validate();
  const Eigen::Vector2d start = *config.start;
  TrackingRun run;
  loop.follow(vision::Led::kRed);
  loop.command_head(*config.start_head);
  loop.command_arm(start);
  int fixated_in_a_row = 0, warmup = 0;
  for (; warmup < config.warmup_ticks && fixated_in_a_row < kFixatedHold; ++warmup) {
    const TickView view = loop.tick();
    const bool arrived = (view.arm - start).cwiseAbs().maxCoeff() < kArmArrivedRad;
    fixated_in_a_row = arrived && view.fixation.fixated ? fixated_in_a_row + 1 : 0;
  }

  Stage1Motion motion(config.motion, start, config.seed);
  run.samples.reserve(config.ticks);
  for (long t = 0; t < config.ticks; ++t) {
    loop.command_arm(motion.next());
    const TickView view = loop.tick();
    run.samples.push_back(sample_of(view, t, loop.stereo_geometry()));
    run.samples.back().fixated = view.fixation.fixated;
    if (on_tick) on_tick(run.samples.back(), view, loop.observation());
    if (progress) progress(t + 1, config.ticks);
  }
  run.summary = summarize_tracking(run.samples);
  run.summary.implausible = loop.implausible_detections();
  run.summary.warmup_fixated = fixated_in_a_row >= kFixatedHold;
  run.summary.warmup_ticks = warmup;
  return run;
}

void write_tracking_csv(const TrackingRun& run, const std::filesystem::path& csv) {
  eyehand::AtomicFileStream file(csv);
  std::ostream& out = file.stream();
  out << "tick,stamp_s,error_px,seen_left,seen_right,status_ok,pan_deg,tilt_deg,joint0_deg,joint1_deg\n";
  out.precision(9);
  for (const TrackingSample& s : run.samples) {
    out << s.tick << ',' << s.stamp_s << ',';
    if (std::isfinite(s.error_px)) out << s.error_px;
    out << ',' << int(s.seen_left) << ',' << int(s.seen_right) << ',' << int(s.status_ok) << ','
        << degrees(s.pan_rad) << ',' << degrees(s.tilt_rad) << ',' << degrees(s.arm[0]) << ','
        << degrees(s.arm[1]) << '\n';
  }
  file.commit();
}

void save_tracking_plot(const TrackingRun& run, const std::filesystem::path& png) {
  Series error{"cyclopean error", {}, {}, "lines", "#1f77b4"};
  Series lost{"hand LED not seen", {}, {}, "points", "#d62728"};
  const double t0 = run.samples.empty() ? 0.0 : run.samples.front().stamp_s;
  for (const TrackingSample& s : run.samples) {
    const double t = s.stamp_s - t0;
    if (std::isfinite(s.error_px)) {
      error.x.push_back(t);
      error.y.push_back(s.error_px);
    } else {
      lost.x.push_back(t);
      lost.y.push_back(0.0);
    }
  }
  Panel panel;
  char title[160];
  std::snprintf(title, sizeof title, "head following the hand LED: RMS %.2f px, max %.2f px, lost %ld of %ld ticks",
                run.summary.rms_error_px, run.summary.max_error_px, run.summary.lost_ticks, run.summary.ticks);
  panel.title = title;
  panel.xlabel = "time (s)";
  panel.ylabel = "fixation error (px)";
  panel.series.push_back(std::move(error));
  if (!lost.x.empty()) panel.series.push_back(std::move(lost));
  Figure figure;
  figure.panels.push_back(std::move(panel));
  figure.width_px = 1000;
  figure.height_px = 450;
  save_png(figure, png);
}

cv::Mat stereo_overlay(const rig::StereoFrame& frame, const TickView& view, const vision::StereoGeometry& camera) {
  const auto ok = [](const cv::Mat& m) { return !m.empty() && m.type() == CV_8UC3; };
  if (!ok(frame.left) || !ok(frame.right) || frame.left.size() != frame.right.size())
    throw std::invalid_argument("stereo_overlay: left and right must be non-empty CV_8UC3 images of one size");
  cv::Mat pair(frame.left.rows, 2 * frame.left.cols, CV_8UC3);
  cv::Mat left = pair.colRange(0, frame.left.cols);
  cv::Mat right = pair.colRange(frame.left.cols, 2 * frame.left.cols);
  frame.left.copyTo(left);
  frame.right.copyTo(right);
  const vision::StereoLedObservation* leds[] = {&view.red, &view.blue};
  const vision::Led names[] = {vision::Led::kRed, vision::Led::kBlue};
  for (int k = 0; k < 2; ++k) {
    vision::draw_observation(left, leds[k]->left, names[k]);
    vision::draw_observation(right, leds[k]->right, names[k]);
  }
  vision::draw_image_centre(left, camera.cx, camera.cy);
  vision::draw_image_centre(right, camera.cx, camera.cy);
  cv::line(pair, {frame.left.cols, 0}, {frame.left.cols, frame.left.rows - 1}, cv::Scalar(255, 255, 255), 1);
  return pair;
}

}  // namespace eyehand::protocols
