// Regions of interest in the hand-eye loop: the simulated camera renders only the local
// search windows, and the loop's detections are those of whole frames to the bit,
// whatever the LEDs do (tracked, placed, hidden, lost).
#include "rig/load.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/tracking.h"
#include "tools/protocols/trajectories.h"
#include "tests/assets.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

namespace eyehand::protocols {
namespace {

// Bitwise equal, NaN equal to NaN: detections must be the same to the last bit.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const vision::LedObservation& a, const vision::LedObservation& b, const std::string& what) {
  EXPECT_EQ(a.seen, b.seen) << what;
  EXPECT_TRUE(same_bits(a.pixel.x(), b.pixel.x()) && same_bits(a.pixel.y(), b.pixel.y()))
      << what << ": " << a.pixel.transpose() << " vs " << b.pixel.transpose();
  EXPECT_TRUE(same_bits(a.area_px, b.area_px)) << what;
}

// Each test on the default rig and on it with camera noise: a region and the whole frame
// read again at the same instant carry the same noise.
class RegionsOfInterest : public ::testing::TestWithParam<std::string> {};

TEST_P(RegionsOfInterest, TheSimulatedCameraDrawsTheRegionsAsInTheWholeFrameForOneReadOnly) {
  auto rig = rig::open_rig(GetParam());
  rig->activate();
  rig::StereoCamera& camera = rig->stereo();
  ASSERT_TRUE(camera.supports_regions());
  ASSERT_TRUE(rig->step());
  const cv::Rect left(250, 180, 107, 107), right(400, 400, 300, 300);  // the right one clipped
  camera.request_regions(left, right);
  rig::StereoFrame part;
  ASSERT_TRUE(camera.read(part));
  EXPECT_EQ(part.left_valid, left);
  EXPECT_EQ(part.right_valid, cv::Rect(400, 400, 240, 80));
  rig::StereoFrame whole;
  ASSERT_TRUE(camera.read(whole));  // no request: the whole images of the same instant
  EXPECT_EQ(whole.left_valid, cv::Rect(0, 0, 640, 480));
  EXPECT_EQ(whole.stamp.time_ns, part.stamp.time_ns);
  EXPECT_EQ(cv::norm(whole.left(left), part.left(left), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(whole.right(part.right_valid), part.right(part.right_valid), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(whole.left, part.left, cv::NORM_L1), 0.0) << "outside the region nothing is drawn";
  rig->cleanup();
}

TEST_P(RegionsOfInterest, TheLoopsDetectionsAreThoseOfWholeFramesToTheBit) {
  // Two identical simulated rigs, one loop asking for regions, one for whole frames,
  // through the same commands: tracking the hand, a target placed, followed and hidden,
  // the hand lost behind the image edge, the target no longer searched.
  auto rig_regions = rig::open_rig(GetParam()), rig_whole = rig::open_rig(GetParam());
  rig_regions->activate();
  rig_whole->activate();
  HandEyeConfig with = experiment_hand_eye_config(), without = with;
  without.regions_of_interest = false;
  HandEyeLoop a(*rig_regions, with), b(*rig_whole, without);
  Stage1MotionConfig motion_config;
  Stage1Motion motion_a(motion_config, motion_config.lower, 5), motion_b(motion_config, motion_config.lower, 5);
  long ticks = 0;
  auto run = [&](int n, const std::string& phase) {
    for (int t = 0; t < n; ++t, ++ticks) {
      a.command_arm(motion_a.next());
      b.command_arm(motion_b.next());
      const TickView va = a.tick(), vb = b.tick();
      const std::string at = phase + ", tick " + std::to_string(ticks);
      ASSERT_TRUE(va.status) << at << ": " << va.status.to_string();
      expect_same(va.red.left, vb.red.left, at + " red left");
      expect_same(va.red.right, vb.red.right, at + " red right");
      expect_same(va.blue.left, vb.blue.left, at + " blue left");
      expect_same(va.blue.right, vb.blue.right, at + " blue right");
      EXPECT_TRUE(same_bits(va.fixation.d_pan_rad, vb.fixation.d_pan_rad) && same_bits(va.fixation.d_tilt_rad, vb.fixation.d_tilt_rad))
          << at;
      EXPECT_EQ(va.arm, vb.arm) << at;
      EXPECT_EQ(va.head, vb.head) << at;
    }
  };
  a.follow(vision::Led::kRed);
  b.follow(vision::Led::kRed);
  run(60, "tracking the hand, the target searched but absent");
  a.search_target(false);
  b.search_target(false);
  run(120, "tracking the hand only");
  const long regions_while_tracking = a.region_frames();
  EXPECT_GT(regions_while_tracking, 100) << "the hand's windows were enough on most ticks";
  a.search_target(true);
  b.search_target(true);
  const Eigen::Vector3d target(0.35, -0.05, 0.95);
  ASSERT_TRUE(rig_regions->target_placer()->place(target));
  ASSERT_TRUE(rig_whole->target_placer()->place(target));
  a.follow(vision::Led::kBlue);
  b.follow(vision::Led::kBlue);
  run(60, "following the placed target");
  ASSERT_TRUE(rig_regions->target_placer()->hide());
  ASSERT_TRUE(rig_whole->target_placer()->hide());
  a.follow(std::nullopt);
  b.follow(std::nullopt);
  a.command_head({0.9, 0.3});  // the head turns away: the hand leaves the images
  b.command_head({0.9, 0.3});
  run(40, "the target hidden, the head turned away");
  EXPECT_EQ(b.region_frames(), 0);
  EXPECT_EQ(b.whole_rereads(), 0);
  EXPECT_GT(a.whole_rereads(), 0) << "a hidden target and a lost hand needed whole frames";
  EXPECT_GT(a.region_frames(), regions_while_tracking) << "the placed target was followed in regions too";
}

INSTANTIATE_TEST_SUITE_P(Rigs, RegionsOfInterest, ::testing::Values(test::kSimRig, test::kCameraNoiseRig),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param == test::kSimRig ? std::string("clean") : std::string("camera_noise");
                         });

}  // namespace
}  // namespace eyehand::protocols
