// Fixation on an independent geometric pan-tilt head: pan about the base's z axis, then
// tilt about the panned horizontal axis, the cyclopean camera at the axes' intersection.
#include "vision/fixation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <stdexcept>

namespace eyehand::vision {
namespace {

// A head whose joint axes are given in its base frame at rest (x forward, y left, z up).
struct Head {
  Eigen::Vector3d pan_axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d tilt_axis = -Eigen::Vector3d::UnitY();  // the shipped rig's
  double pan = 0.0, tilt = 0.0;                            // rad

  // Base frame -> cyclopean optical frame (x right, y down, z forward).
  Eigen::Vector3d to_optical(const Eigen::Vector3d& p_base) const {
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(pan, pan_axis) * Eigen::AngleAxisd(tilt, tilt_axis)).matrix();
    const Eigen::Vector3d h = r.transpose() * p_base;
    return {-h.y(), -h.z(), h.x()};
  }
};

// The pixel measurement of an ideal parallel stereo pair, then the library's triangulation.
StereoPoint observe(const StereoGeometry& cam, const Head& head, const Eigen::Vector3d& target) {
  const Eigen::Vector3d p = head.to_optical(target);
  const double half_b = 0.5 * cam.baseline_m;
  const Eigen::Vector2d left(cam.cx + cam.fx * (p.x() + half_b) / p.z(), cam.cy + cam.fy * p.y() / p.z());
  const Eigen::Vector2d right(cam.cx + cam.fx * (p.x() - half_b) / p.z(), cam.cy + cam.fy * p.y() / p.z());
  return triangulate(cam, left, right);
}

// Random reachable-looking targets within ~20 deg of the resting line of sight.
std::vector<Eigen::Vector3d> targets(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> range(0.3, 1.5), azimuth(-0.35, 0.35), elevation(-0.3, 0.25);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < count; ++i) {
    const double r = range(rng), az = azimuth(rng), el = elevation(rng);
    out.emplace_back(r * std::cos(el) * std::cos(az), r * std::cos(el) * std::sin(az), r * std::sin(el));
  }
  return out;
}

// Runs `ticks` control ticks; returns the final cyclopean error (px), or +inf if lost.
double run(const FixationController& controller, Head head, const Eigen::Vector3d& target, int ticks) {
  const StereoGeometry cam;
  for (int t = 0; t < ticks; ++t) {
    const FixationCommand command = controller.correction(observe(cam, head, target));
    if (!command.valid) return INFINITY;
    head.pan += command.d_pan_rad;
    head.tilt += command.d_tilt_rad;
  }
  const StereoPoint end = observe(cam, head, target);
  return end.valid() ? FixationController::error_px(end) : INFINITY;
}

TEST(FixationConfig, DefaultsAreValidAndBadFieldsNamed) {
  EXPECT_NO_THROW(FixationConfig{}.validate());
  FixationConfig c;
  c.pan_sign = 0.5;
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pan_sign"), std::string::npos) << e.what();
  }
  c = {};
  c.max_step_rad = 0.0;
  EXPECT_THROW(FixationController{c}, std::invalid_argument);
  c = {};
  c.gain = 3.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(FixationSigns, FromAxes) {
  FixationSigns s = fixation_signs_from_axes({0, 0, 1}, {0, -1, 0});  // the shipped rig
  EXPECT_EQ(s.pan_sign, 1.0);
  EXPECT_EQ(s.tilt_sign, 1.0);
  s = fixation_signs_from_axes({0, 0, -2}, {0, 1, 0});
  EXPECT_EQ(s.pan_sign, -1.0);
  EXPECT_EQ(s.tilt_sign, -1.0);
  EXPECT_THROW(fixation_signs_from_axes({1, 0, 0}, {0, 1, 0}), std::invalid_argument);
  EXPECT_THROW(fixation_signs_from_axes({0, 0, 1}, {0, 0, 1}), std::invalid_argument);
}

TEST(FixationController, TargetRightAndBelowTurnsTheGazeRightAndDown) {
  const FixationController controller;  // shipped rig: +pan turns left, +tilt turns up
  const StereoGeometry cam;
  const Head head;
  // 0.2 m right of and 0.1 m below the line of sight (base frame y left, z up).
  const FixationCommand c = controller.correction(observe(cam, head, {1.0, -0.2, -0.1}));
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.d_pan_rad, -std::atan(0.2), 1e-9);
  EXPECT_NEAR(c.d_tilt_rad, -std::atan(0.1 / std::hypot(0.2, 1.0)), 1e-9);
  EXPECT_FALSE(c.fixated);
}

TEST(FixationController, ConvergesWithin25TicksOnTheShippedAxes) {
  const FixationController controller;
  for (const Eigen::Vector3d& target : targets(11, 20)) {
    const double error = run(controller, Head{}, target, 25);
    EXPECT_LT(error, 2.0) << "target " << target.transpose();
  }
}

TEST(FixationController, ConvergesOnOtherAxesWithTheirDerivedSigns) {
  Head head;
  head.pan_axis = -Eigen::Vector3d::UnitZ();
  head.tilt_axis = Eigen::Vector3d::UnitY();
  const FixationSigns signs = fixation_signs_from_axes(head.pan_axis, head.tilt_axis);
  FixationConfig config;
  config.pan_sign = signs.pan_sign;
  config.tilt_sign = signs.tilt_sign;
  const FixationController controller(config);
  for (const Eigen::Vector3d& target : targets(12, 20)) {
    EXPECT_LT(run(controller, head, target, 25), 2.0) << "target " << target.transpose();
  }
  // With the shipped rig's signs on this head, fixation runs away (or loses the target).
  const FixationController wrong;
  int diverged = 0;
  for (const Eigen::Vector3d& target : targets(12, 20)) diverged += run(wrong, head, target, 25) > 50.0;
  EXPECT_GE(diverged, 18);
}

TEST(FixationController, StepsAreSaturatedAndScaledByGain) {
  FixationConfig config;
  config.max_step_rad = 0.05;
  config.gain = 0.5;
  const FixationController controller(config);
  const StereoGeometry cam;
  const FixationCommand big = controller.correction(observe(cam, Head{}, {1.0, 0.5, 0.4}));
  EXPECT_DOUBLE_EQ(big.d_pan_rad, 0.05);
  EXPECT_DOUBLE_EQ(big.d_tilt_rad, 0.05);
  const FixationCommand small = controller.correction(observe(cam, Head{}, {1.0, 0.02, 0.0}));
  EXPECT_NEAR(small.d_pan_rad, 0.5 * std::atan(0.02), 1e-9);
}

TEST(FixationController, InvalidMeasurementHoldsTheHead) {
  const FixationController controller;
  const StereoPoint invalid = triangulate(StereoGeometry{}, {300, 240}, {310, 240});  // d < 0
  const FixationCommand c = controller.correction(invalid);
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.d_pan_rad, 0.0);
  EXPECT_EQ(c.d_tilt_rad, 0.0);
  EXPECT_FALSE(c.fixated);
  EXPECT_FALSE(controller.fixated(invalid));
}

TEST(FixationController, FixatedWithinTolerance) {
  const FixationController controller;
  const StereoGeometry cam;
  // On the cyclopean axis at 0.8 m: each eye is off by half the disparity, the mean is zero.
  const StereoPoint on_axis = observe(cam, Head{}, {0.8, 0.0, 0.0});
  EXPECT_TRUE(controller.fixated(on_axis));
  EXPECT_NEAR(FixationController::error_px(on_axis), 0.0, 1e-9);
  const StereoPoint off = observe(cam, Head{}, {0.8, -0.01, 0.0});  // 8.6 px right
  EXPECT_FALSE(controller.fixated(off));
  EXPECT_NEAR(FixationController::error_px(off), cam.fx * 0.01 / 0.8, 1e-9);
}

}  // namespace
}  // namespace eyehand::vision
