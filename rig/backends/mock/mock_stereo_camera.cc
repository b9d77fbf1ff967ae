#include "rig/backends/mock/mock_stereo_camera.h"

#include "rig/seed.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <random>

namespace eyehand::rig::mock {

MockStereoCamera::MockStereoCamera(const ComponentContext& ctx, const MockWorld& world)
    : StereoCamera(ctx.name), world_(world), seed_(ctx.seed) {
  const Params& p = ctx.params;
  spec_.width = p.get_in<int>("width", spec_.width, 1, kMaxImageSide, "px");
  spec_.height = p.get_in<int>("height", spec_.height, 1, kMaxImageSide, "px");
  spec_.fx = p.get<double>("fx", spec_.fx);
  spec_.fy = p.get<double>("fy", spec_.fy);
  spec_.cx = p.get<double>("cx", (spec_.width - 1) / 2.0);
  spec_.cy = p.get<double>("cy", (spec_.height - 1) / 2.0);
  spec_.baseline_m = world.options.baseline;
  led_radius_ = p.get<double>("led_radius", led_radius_);
  if (!(led_radius_ > 0)) p.fail("led_radius", "must be > 0 m");
  try {
    spec_.validate();
  } catch (const std::invalid_argument& e) {
    p.fail("", e.what());
  }
  faults_ = FaultOptions::read(p.section("faults"), true);
  const std::string clock = p.get<std::string>("clock", "simulation");
  if (clock != "simulation" && clock != "host_steady") p.fail("clock", "expected simulation or host_steady, got '" + clock + "'");
  host_clock_ = clock == "host_steady";
  latency_ = p.get<double>("latency", 0.0);
  if (!(latency_ >= 0.0 && latency_ < 1.0)) p.fail("latency", "expected a delay in [0, 1) s");
  p.finish();
}

void MockStereoCamera::do_configure() {
  set_spec(spec_);
  // A floor-like vertical gradient: dark enough for saturated LEDs to stand out.
  background_.create(spec_.height, spec_.width, CV_8UC3);
  for (int y = 0; y < spec_.height; ++y) {
    const auto shade = static_cast<unsigned char>(60 + (70 * y) / std::max(1, spec_.height - 1));
    background_.row(y).setTo(cv::Scalar(shade, shade + 5, shade + 10));
  }
  have_last_ = false;
  last_tick_ = ~0ull;
}

void MockStereoCamera::do_cleanup() {
  last_ = StereoFrame{};
  background_.release();
}

bool MockStereoCamera::decide(int every, double probability, std::uint64_t tick, std::uint64_t salt) const {
  if (every > 0 && tick % static_cast<std::uint64_t>(every) == static_cast<std::uint64_t>(every - 1)) return true;
  if (probability <= 0) return false;
  std::mt19937_64 rng(derive_seed(seed_ ^ salt, std::to_string(tick)));
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < probability;
}

void MockStereoCamera::draw(std::uint64_t tick, StereoFrame& out) const {
  const int w = spec_.width, h = spec_.height;
  constexpr int kShift = 4;  // sub-pixel disc centres, 1/16 px
  for (int side : {-1, +1}) {
    cv::Mat img = background_.clone();
    const Eigen::Isometry3d eye = world_.eye_pose(side);
    auto disc = [&](const Eigen::Vector3d& p, const cv::Scalar& bgr) {
      const Eigen::Vector3d c = eye.inverse() * p;
      if (c.z() <= 0.05) return;
      const double u = spec_.fx * c.x() / c.z() + spec_.cx;
      const double v = spec_.fy * c.y() / c.z() + spec_.cy;
      const double r = std::max(1.5, spec_.fx * led_radius_ / c.z());
      if (u < -r || v < -r || u > w + r || v > h + r) return;
      cv::circle(img, cv::Point(static_cast<int>(std::lround(u * (1 << kShift))), static_cast<int>(std::lround(v * (1 << kShift)))),
                 static_cast<int>(std::lround(r * (1 << kShift))), bgr, cv::FILLED, cv::LINE_AA, kShift);
    };
    if (world_.target) disc(*world_.target, cv::Scalar(255, 40, 20));
    disc(world_.hand_position(), cv::Scalar(20, 30, 255));
    if (faults_.noise_stddev > 0) {
      std::mt19937_64 rng(derive_seed(seed_, "noise" + std::to_string(tick) + (side < 0 ? "L" : "R")));
      std::normal_distribution<double> noise(0.0, faults_.noise_stddev);
      for (int y = 0; y < h; ++y) {
        auto* row = img.ptr<unsigned char>(y);
        for (int x = 0; x < 3 * w; ++x) row[x] = cv::saturate_cast<unsigned char>(row[x] + noise(rng));
      }
    }
    (side < 0 ? out.left : out.right) = img;
  }
  // Before the first step there is no tick end yet: the frame is of now.
  const std::int64_t host_ns = world_.host_time_ns != 0 ? world_.host_time_ns
                                                         : std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                               std::chrono::steady_clock::now().time_since_epoch()).count();
  out.stamp.time_ns = host_clock_ ? host_ns - seconds_to_ns(latency_) : world_.time_ns;
  out.stamp.domain = host_clock_ ? ClockDomain::kHostSteady : ClockDomain::kSimulation;
  out.stamp.sequence = tick;
}

Status MockStereoCamera::do_read(StereoFrame& frame) {
  const std::uint64_t tick = world_.ticks;
  if (faults_.fail_after_ticks >= 0 && static_cast<std::int64_t>(tick) >= faults_.fail_after_ticks) {
    return {StatusCode::kDeviceError, "mock camera '" + name() + "': injected device fault after " +
                                          std::to_string(faults_.fail_after_ticks) + " ticks"};
  }
  if (tick == last_tick_) {  // read twice in one tick: the same frame, not a fault
    if (last_scene_ != world_.scene_version) {
      draw(tick, last_);  // the target moved since: the same instant, redrawn
      last_scene_ = world_.scene_version;
    }
    frame = last_;
    return Status::ok();
  }
  if (tick > 0 && decide(faults_.drop_every, faults_.drop_probability, tick, 0x64726f70ull)) {
    return {StatusCode::kNoData, "mock camera '" + name() + "': frame of tick " + std::to_string(tick) + " dropped"};
  }
  if (have_last_ && decide(faults_.duplicate_every, faults_.duplicate_probability, tick, 0x64757031ull)) {
    frame = last_;
    return {StatusCode::kStale, "mock camera '" + name() + "': frame of tick " + std::to_string(tick) +
                                    " repeats sequence " + std::to_string(last_.stamp.sequence)};
  }
  draw(tick, last_);
  last_tick_ = tick;
  last_scene_ = world_.scene_version;
  have_last_ = true;
  frame = last_;
  return Status::ok();
}

}  // namespace eyehand::rig::mock
