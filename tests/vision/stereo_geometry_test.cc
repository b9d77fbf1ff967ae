// Stereo geometry against an independent ideal parallel pinhole model written here.
#include "vision/stereo_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace eyehand::vision {
namespace {

// Projects a point in the cyclopean frame (x right, y down, z forward, m) into the left
// (optical centre at x = -B/2) and right (x = +B/2) cameras; returns pixels (u, v).
struct Projection {
  Eigen::Vector2d left, right;
};
Projection project(const StereoGeometry& cam, const Eigen::Vector3d& p) {
  const double half_b = 0.5 * cam.baseline_m;
  return {{cam.cx + cam.fx * (p.x() + half_b) / p.z(), cam.cy + cam.fy * p.y() / p.z()},
          {cam.cx + cam.fx * (p.x() - half_b) / p.z(), cam.cy + cam.fy * p.y() / p.z()}};
}

TEST(StereoGeometry, DefaultsAreValidAndMatchTheBumblebee) {
  const StereoGeometry cam;
  EXPECT_NO_THROW(cam.validate());
  const StereoGeometry fov = StereoGeometry::from_hfov(640, 480, 50.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(fov.fx, cam.fx, 0.05);
  EXPECT_EQ(fov.fy, fov.fx);
  EXPECT_DOUBLE_EQ(fov.cx, cam.cx);
  EXPECT_DOUBLE_EQ(fov.cy, cam.cy);
  EXPECT_DOUBLE_EQ(fov.baseline_m, 0.12);
}

TEST(StereoGeometry, BadFieldsThrowNamingTheField) {
  StereoGeometry cam;
  cam.baseline_m = 0.0;
  try {
    cam.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("baseline_m"), std::string::npos) << e.what();
  }
  cam = {};
  cam.fx = -1.0;
  EXPECT_THROW(cam.validate(), std::invalid_argument);
  cam = {};
  cam.fy = 0.0;
  EXPECT_THROW(cam.validate(), std::invalid_argument);
  cam = {};
  cam.cx = std::nan("");
  EXPECT_THROW(cam.validate(), std::invalid_argument);
  EXPECT_THROW(StereoGeometry::from_hfov(0, 480, 0.8), std::invalid_argument);
  EXPECT_THROW(StereoGeometry::from_hfov(640, 480, 4.0), std::invalid_argument);
}

TEST(StereoGeometry, CentredCoordinates) {
  const StereoGeometry cam;
  EXPECT_EQ(cam.to_centered({319.5, 239.5}), Eigen::Vector2d(0, 0));
  EXPECT_EQ(cam.to_centered({0, 0}), Eigen::Vector2d(-319.5, -239.5));
  EXPECT_EQ(cam.to_pixel(cam.to_centered({12.25, 400.5})), Eigen::Vector2d(12.25, 400.5));
}

TEST(Triangulate, ExactProjectionsGiveThePoint) {
  const StereoGeometry cam;
  const Eigen::Vector3d p(0.1, -0.05, 0.7);
  const Projection proj = project(cam, p);
  const StereoPoint s = triangulate(cam, proj.left, proj.right);
  ASSERT_TRUE(s.valid());
  EXPECT_LT((s.position_m - p).norm(), 1e-12);
  EXPECT_NEAR(s.disparity_px, cam.fx * cam.baseline_m / p.z(), 1e-9);
}

// A real camera's pixels are not square (a calibration gives fx != fy): projected with
// fx across and fy down, the point comes back in all three coordinates; taking fx for
// both, as one focal length would, puts Y off by fy / fx.
TEST(Triangulate, NonSquarePixelsGiveThePointWithFxAndFy) {
  StereoGeometry cam;
  cam.fx = 702.0;
  cam.fy = 655.0;
  cam.cx = 331.2;
  cam.cy = 228.7;
  const Eigen::Vector3d p(0.1, -0.15, 0.8);
  const Projection proj = project(cam, p);
  const StereoPoint s = triangulate(cam, proj.left, proj.right);
  ASSERT_TRUE(s.valid());
  EXPECT_LT((s.position_m - p).norm(), 1e-12);
  StereoGeometry one_focal_length = cam;
  one_focal_length.fy = cam.fx;
  const StereoPoint wrong = triangulate(one_focal_length, proj.left, proj.right);
  EXPECT_NEAR(wrong.position_m.y(), p.y() * cam.fy / cam.fx, 1e-12);
}

TEST(Triangulate, NoisyProjectionsWithinTwoPercentOfDepth) {
  StereoGeometry cam;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> depth(0.3, 1.5), angle(-0.35, 0.35);
  std::normal_distribution<double> noise(0.0, 0.1);
  double worst = 0.0;
  for (int i = 0; i < 500; ++i) {
    const double z = depth(rng);
    const Eigen::Vector3d p(z * std::tan(angle(rng)), z * std::tan(0.7 * angle(rng)), z);
    Projection proj = project(cam, p);
    for (Eigen::Vector2d* px : {&proj.left, &proj.right}) *px += Eigen::Vector2d(noise(rng), noise(rng));
    const StereoPoint s = triangulate(cam, proj.left, proj.right);
    ASSERT_TRUE(s.valid());
    const double relative = (s.position_m - p).norm() / z;
    EXPECT_LT(relative, 0.02) << "point " << p.transpose();
    worst = std::max(worst, relative);
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(Triangulate, NonPositiveDisparityIsInvalid) {
  const StereoGeometry cam;
  for (double d : {0.0, -0.5, -40.0}) {
    const StereoPoint s = triangulate(cam, {300.0 + d, 200.0}, {300.0, 201.0});
    EXPECT_FALSE(s.valid());
    EXPECT_EQ(s.status, TriangulationStatus::kNonPositiveDisparity);
    EXPECT_TRUE(s.position_m.array().isNaN().all());
    EXPECT_TRUE(std::isnan(s.vergence_rad));
    EXPECT_DOUBLE_EQ(s.disparity_px, d);
  }
  const StereoPoint nan = triangulate(cam, {std::nan(""), 1.0}, {3.0, 4.0});
  EXPECT_EQ(nan.status, TriangulationStatus::kNonFinite);
  EXPECT_STREQ(to_string(nan.status), "non-finite input");
}

TEST(Triangulate, VergenceIsTheAngleBetweenTheLinesOfSight) {
  const StereoGeometry cam;
  for (double z : {0.3, 0.6, 1.5}) {
    const Eigen::Vector3d p(0.0, 0.0, z);
    const Projection proj = project(cam, p);
    const StereoPoint s = triangulate(cam, proj.left, proj.right);
    ASSERT_TRUE(s.valid());
    const Eigen::Vector3d to_left = p - Eigen::Vector3d(-0.5 * cam.baseline_m, 0, 0);
    const Eigen::Vector3d to_right = p - Eigen::Vector3d(0.5 * cam.baseline_m, 0, 0);
    const double angle = std::acos(to_left.normalized().dot(to_right.normalized()));
    EXPECT_NEAR(s.vergence_rad, angle, 1e-9);
    // On the cyclopean axis: the mean image position is the centre, each eye is d/2 off.
    EXPECT_LT(s.cyclopean_px.norm(), 1e-9);
    EXPECT_NEAR(cam.to_centered(proj.left).x(), 0.5 * s.disparity_px, 1e-9);
  }
  EXPECT_TRUE(std::isnan(vergence_from_depth(0.0, 0.12)));
}

TEST(Triangulate, CyclopeanPositionIsTheMeanOfBothEyes) {
  const StereoGeometry cam;
  const Eigen::Vector2d c = cyclopean_position(cam, {329.5, 250.5}, {309.5, 248.5});
  EXPECT_EQ(c, Eigen::Vector2d(0.0, 10.0));
}

}  // namespace
}  // namespace eyehand::vision
