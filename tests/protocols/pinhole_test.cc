// The one pinhole type (model/core/pinhole.h): its field of view against the tangent of the
// half angle, its matrix against a projection done by hand, its checks naming the field, and
// the rig, renderer and vision all holding the same intrinsics without a copy made field
// by field.
#include "model/core/pinhole.h"
#include "rig/stereo_camera.h"
#include "sim/render/camera.h"
#include "vision/stereo_geometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>

namespace eyehand {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Pinhole, AFieldOfViewGivesTheFocalLengthOfItsHalfAngle) {
  // 90 degrees across 640 px: the image's edge is one focal length from its centre.
  const PinholeIntrinsics k = PinholeIntrinsics::from_hfov(640, 480, std::numbers::pi / 2);
  EXPECT_NEAR(k.fx, 320.0, 1e-9);
  EXPECT_EQ(k.fy, k.fx);
  EXPECT_EQ(k.cx, 319.5);
  EXPECT_EQ(k.cy, 239.5);
  // The default camera is the experiments' 50 degrees over 640 px.
  EXPECT_NEAR(PinholeIntrinsics{}.fx, 320.0 / std::tan(25.0 * std::numbers::pi / 180.0), 0.05);
  EXPECT_THAT([] { PinholeIntrinsics::from_hfov(640, 480, std::numbers::pi); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("hfov")));
}

TEST(Pinhole, TheMatrixProjectsAsThePinholeEquations) {
  PinholeIntrinsics k;
  k.fx = 702.5, k.fy = 655.25, k.cx = 331.2, k.cy = 228.7;
  const Eigen::Vector3d p(0.13, -0.07, 1.9);
  const Eigen::Vector3d h = k.intrinsic_matrix() * p;
  EXPECT_NEAR(h.x() / h.z(), 702.5 * 0.13 / 1.9 + 331.2, 1e-9);
  EXPECT_NEAR(h.y() / h.z(), 655.25 * -0.07 / 1.9 + 228.7, 1e-9);
  const Eigen::Vector2d pixel(12.25, 400.5);
  EXPECT_EQ(k.to_centered(pixel), Eigen::Vector2d(12.25 - 331.2, 400.5 - 228.7));
  EXPECT_EQ(k.to_pixel(k.to_centered(pixel)), pixel);
}

TEST(Pinhole, ChecksNameTheOwnerAndTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto refused = [](auto k, const char* field) {
    EXPECT_THAT([&] { k.validate("left eye"); }, ThrowsMessage<std::invalid_argument>(HasSubstr(std::string("left eye.") + field)));
  };
  PinholeIntrinsics k;
  EXPECT_NO_THROW(k.validate());
  refused(PinholeIntrinsics{0}, "width");
  refused(PinholeIntrinsics{640, kMaxImageSide + 1}, "height");
  refused(PinholeIntrinsics{640, 480, -1.0}, "fx");
  refused(PinholeIntrinsics{640, 480, 600.0, nan}, "fy");
  refused(PinholeIntrinsics{640, 480, 600.0, 600.0, 640.0}, "cx");  // beyond the last pixel's edge
  refused(PinholeIntrinsics{640, 480, 600.0, 600.0, 319.5, -0.6}, "cy");
  StereoIntrinsics s;
  EXPECT_NO_THROW(s.validate());
  s.baseline_m = 0;
  refused(s, "baseline_m");
}

TEST(Pinhole, TheRigTheRendererAndVisionShareOneType) {
  static_assert(std::is_same_v<rig::StereoSpec, vision::StereoGeometry>);
  static_assert(std::is_same_v<rig::CameraSpec, PinholeIntrinsics>);
  static_assert(std::is_base_of_v<PinholeIntrinsics, render::PinholeCamera>);
  rig::StereoSpec spec;
  spec.width = 320, spec.height = 240, spec.fx = 351.0, spec.fy = 349.5, spec.cx = 160.2, spec.cy = 118.9;
  spec.baseline_m = 0.063;
  const render::PinholeCamera eye(spec);
  EXPECT_EQ(static_cast<const PinholeIntrinsics&>(eye), spec.eye());
  EXPECT_EQ(eye.near_m, 0.05);
  const vision::StereoGeometry& geometry = spec;
  // Triangulation reads the rig's own numbers: a point 2 m ahead and 0.1 m right of the
  // cyclopean centre, projected with them, comes back.
  const double z = 2.0, x = 0.1;
  const Eigen::Vector2d left(spec.fx * (x + spec.baseline_m / 2) / z + spec.cx, spec.cy);
  const Eigen::Vector2d right(spec.fx * (x - spec.baseline_m / 2) / z + spec.cx, spec.cy);
  const vision::StereoPoint point = vision::triangulate(geometry, left, right);
  ASSERT_EQ(point.status, vision::TriangulationStatus::kOk);
  EXPECT_NEAR(point.position_m.z(), z, 1e-9);
  EXPECT_NEAR(point.position_m.x(), x, 1e-9);
}

}  // namespace
}  // namespace eyehand
