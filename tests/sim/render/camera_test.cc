// PinholeCamera validation and projection; the GL projection matrix checked against
// project() as pure maths (the rendered agreement is in led_centroid_test.cc); a
// sphere's image bounds against the projections of points sampled on it.
#include "sim/render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace eyehand::render {
namespace {

PinholeCamera good_camera() {
  PinholeCamera c;
  c.fx = 690.0;
  c.fy = 684.0;
  c.cx = 317.3;
  c.cy = 242.8;
  return c;
}

void expect_rejected(const PinholeCamera& c, const std::string& field) {
  try {
    c.validate();
    FAIL() << "expected " << field << " to be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("PinholeCamera." + field), std::string::npos) << e.what();
  }
}

TEST(PinholeCamera, AcceptsAValidCamera) { EXPECT_NO_THROW(good_camera().validate()); }

TEST(PinholeCamera, RejectsEachInvalidFieldByName) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto c = good_camera(); c.width = 0; expect_rejected(c, "width");
  c = good_camera(); c.height = -480; expect_rejected(c, "height");
  c = good_camera(); c.fx = 0; expect_rejected(c, "fx");
  c = good_camera(); c.fx = inf; expect_rejected(c, "fx");
  c = good_camera(); c.fy = nan; expect_rejected(c, "fy");
  c = good_camera(); c.fy = -5; expect_rejected(c, "fy");
  c = good_camera(); c.cx = 700; expect_rejected(c, "cx");
  c = good_camera(); c.cx = -1; expect_rejected(c, "cx");
  c = good_camera(); c.cy = 480; expect_rejected(c, "cy");
  c = good_camera(); c.near_m = 0; expect_rejected(c, "near_m");
  c = good_camera(); c.far_m = 0.01; expect_rejected(c, "far_m");
  c = good_camera(); c.far_m = inf; expect_rejected(c, "far_m");
}

TEST(PinholeCamera, MessageCarriesTheValue) {
  auto c = good_camera();
  c.fy = -12.5;
  try {
    c.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-12.5"), std::string::npos) << e.what();
  }
}

TEST(PinholeCamera, FromHfovPutsThePrincipalPointAtTheImageCentre) {
  const auto c = PinholeCamera::from_hfov(640, 480, 50.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(c.cx, 319.5);
  EXPECT_DOUBLE_EQ(c.cy, 239.5);
  EXPECT_NEAR(c.fx, 320.0 / std::tan(25.0 * M_PI / 180.0), 1e-9);
  EXPECT_THROW(PinholeCamera::from_hfov(640, 480, 0.0), std::invalid_argument);
}

TEST(Project, FollowsTheOpticalConvention) {
  const auto c = good_camera();
  Eigen::Isometry3d world_T_optical = Eigen::Isometry3d::Identity();
  world_T_optical.translation() = Eigen::Vector3d(1, 2, 3);
  // On the optical axis: the principal point.
  auto p = project(c, world_T_optical, Eigen::Vector3d(1, 2, 5));
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->x(), c.cx);
  EXPECT_DOUBLE_EQ(p->y(), c.cy);
  // x right, y down.
  p = project(c, world_T_optical, Eigen::Vector3d(1.1, 2.2, 5));
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->x(), c.fx * 0.1 / 2 + c.cx);
  EXPECT_DOUBLE_EQ(p->y(), c.fy * 0.2 / 2 + c.cy);
  // Behind the camera.
  EXPECT_FALSE(project(c, world_T_optical, Eigen::Vector3d(1, 2, 2)));
}

// The GL matrix sends a point at pixel (u, v) to window coordinates (u + 0.5, v + 0.5)
// and maps near/far to depth -1/+1.
TEST(GlProjection, AgreesWithProjectUnderThePixelConvention) {
  const auto c = good_camera();
  const Eigen::Matrix4d p = gl_projection(c);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(-0.5, 0.5), depth(0.1, 5.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d pt(xy(rng), xy(rng), depth(rng));
    const auto uv = project(c, Eigen::Isometry3d::Identity(), pt);
    ASSERT_TRUE(uv);
    const Eigen::Vector4d clip = p * pt.homogeneous();
    const double wx = (clip.x() / clip.w() + 1.0) * 0.5 * c.width;
    const double wy = (clip.y() / clip.w() + 1.0) * 0.5 * c.height;
    EXPECT_NEAR(wx, uv->x() + 0.5, 1e-9);
    EXPECT_NEAR(wy, uv->y() + 0.5, 1e-9);
  }
  const Eigen::Vector4d near_clip = p * Eigen::Vector4d(0, 0, c.near_m, 1);
  const Eigen::Vector4d far_clip = p * Eigen::Vector4d(0, 0, c.far_m, 1);
  EXPECT_NEAR(near_clip.z() / near_clip.w(), -1.0, 1e-12);
  EXPECT_NEAR(far_clip.z() / far_clip.w(), 1.0, 1e-12);
}

TEST(LinearizeDepth, InvertsTheProjection) {
  const auto c = good_camera();
  const Eigen::Matrix4d p = gl_projection(c);
  for (double z : {0.05, 0.3, 1.0, 2.5, 9.9}) {
    const Eigen::Vector4d clip = p * Eigen::Vector4d(0, 0, z, 1);
    const double d = 0.5 * (clip.z() / clip.w() + 1.0);
    EXPECT_NEAR(linearize_depth(c, d), z, 1e-9 * z);
  }
  EXPECT_TRUE(std::isinf(linearize_depth(c, 1.0)));
}

// Every sampled point of the sphere projects inside the bounds, and the bounds are
// tight: the sampled extremes come within a fraction of a pixel of them.
TEST(SphereImageBounds, HoldEveryPointOfTheSphereAndNoMore) {
  const auto c = good_camera();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lateral(-1.5, 1.5), depth(0.6, 4.0), size(0.01, 0.4);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d centre(lateral(rng), lateral(rng), depth(rng));
    const double r = std::min(size(rng), 0.9 * centre.z());
    const auto box = sphere_image_bounds(c, centre, r);
    ASSERT_TRUE(box) << "trial " << trial;
    Eigen::AlignedBox2d seen;
    for (int k = 0; k < 20000; ++k) {
      const Eigen::Vector3d n = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      const auto uv = project(c, Eigen::Isometry3d::Identity(), centre + r * n);
      ASSERT_TRUE(uv);
      EXPECT_TRUE(box->exteriorDistance(*uv) < 1e-9) << "trial " << trial << ": " << uv->transpose() << " outside";
      seen.extend(*uv);
    }
    const double span = box->sizes().maxCoeff();
    EXPECT_LT((box->min() - seen.min()).cwiseAbs().maxCoeff(), 0.01 * span + 0.5) << "trial " << trial;
    EXPECT_LT((box->max() - seen.max()).cwiseAbs().maxCoeff(), 0.01 * span + 0.5) << "trial " << trial;
  }
}

TEST(SphereImageBounds, ClippedSpheresCoverNothingAndOnesAtTheCameraEverything) {
  const auto c = good_camera();
  EXPECT_FALSE(sphere_image_bounds(c, Eigen::Vector3d(0, 0, -1.0), 0.2));          // behind
  EXPECT_FALSE(sphere_image_bounds(c, Eigen::Vector3d(0, 0, 0.02), 0.01));         // nearer than near_m
  EXPECT_FALSE(sphere_image_bounds(c, Eigen::Vector3d(0, 0, c.far_m + 1), 0.5));   // beyond far_m
  const auto around = sphere_image_bounds(c, Eigen::Vector3d(0.3, 0, 0.1), 0.5);  // reaches Z = 0
  ASSERT_TRUE(around);
  EXPECT_TRUE(std::isinf(around->min().x()) && std::isinf(around->max().y()));
}

// A camera straight above the origin looking down: with world +z along the line of
// sight there is no default up, so one is given. Image up (-v) toward world +x, so image
// right (+u) is world -y: a point at +x lands above the centre, one at -y to its right.
TEST(OpticalLookAt, AnExplicitUpTurnsTheImageAndLetsTheCameraLookStraightDown) {
  const Eigen::Vector3d eye(0, 0, 2), below(0, 0, 0);
  EXPECT_THROW(optical_look_at(eye, below), std::invalid_argument);
  const Eigen::Isometry3d down = optical_look_at(eye, below, Eigen::Vector3d::UnitX());
  PinholeCamera camera = PinholeCamera::from_hfov(64, 48, 1.0);
  const auto ahead = project(camera, down, {0.2, 0.0, 0.0});
  const auto right = project(camera, down, {0.0, -0.2, 0.0});
  ASSERT_TRUE(ahead && right);
  EXPECT_NEAR(ahead->x(), camera.cx, 1e-9);
  EXPECT_NEAR(ahead->y(), camera.cy - camera.fy * 0.2 / 2.0, 1e-9);
  EXPECT_NEAR(right->x(), camera.cx + camera.fx * 0.2 / 2.0, 1e-9);
  EXPECT_NEAR(right->y(), camera.cy, 1e-9);
  // The default up is world +z, given or not; an up along the line of sight is refused.
  const Eigen::Isometry3d side = optical_look_at(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero());
  EXPECT_TRUE(side.isApprox(optical_look_at(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 3)), 1e-12));
  EXPECT_THROW(optical_look_at(eye, below, Eigen::Vector3d(0, 0, -1)), std::invalid_argument);
  // An up with a part along the axis counts only with its part across it.
  EXPECT_TRUE(down.isApprox(optical_look_at(eye, below, Eigen::Vector3d(1, 0, 5)), 1e-12));
}

}  // namespace
}  // namespace eyehand::render
