// The rig's camera spec reaches vision whole: both focal lengths, the principal point
// and the baseline, and a spec vision cannot use is refused naming the field.
#include "tools/protocols/camera_geometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace eyehand::protocols {
namespace {

TEST(CameraGeometry, TheRigsSpecReachesVisionWithBothFocalLengths) {
  rig::StereoSpec spec;
  spec.fx = 702.5;
  spec.fy = 655.25;
  spec.cx = 331.2;
  spec.cy = 228.7;
  spec.baseline = 0.063;
  const vision::StereoGeometry g = stereo_geometry(spec);
  EXPECT_EQ(g.fx, spec.fx);
  EXPECT_EQ(g.fy, spec.fy);
  EXPECT_EQ(g.cx, spec.cx);
  EXPECT_EQ(g.cy, spec.cy);
  EXPECT_EQ(g.baseline_m, spec.baseline);
  spec.fy = 0;
  EXPECT_THAT([&] { stereo_geometry(spec); }, ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("fy")));
}

}  // namespace
}  // namespace eyehand::protocols
