// Mono cameras (kind camera) on the simulated rig: a camera on the world or on a link,
// or at a URDF frame, beside or instead of the stereo pair. Checked against the pinhole
// model worked by hand, against the stereo pair's left eye at the same pose, and against
// the link that carries it.
#include "tests/rig/rig_test_support.h"


#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <string>

namespace eyehand::rig::testing {
namespace {

using ::testing::HasSubstr;

// Centroid (px) of the blue target LED's pixels.
cv::Point2d blue_centroid(const cv::Mat& bgr) {
  cv::Mat blue;
  cv::inRange(bgr, cv::Scalar(150, 0, 0), cv::Scalar(255, 120, 90), blue);
  const cv::Moments m = cv::moments(blue, true);
  EXPECT_GT(m.m00, 5) << "the target LED is not in the image";
  return m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d(-1, -1);
}

TEST(MonoCamera, AWorldMountedCameraSeesTheTargetWhereThePinholeModelPutsIt) {
  // Looking along world +y from (1, -1.2, 0.9): the optical x is world +x, y is world -z.
  // The target at (1.1, -0.2, 0.85) is X = 0.1, Y = 0.05, Z = 1 m in the camera:
  // u = cx + fx X / Z, v = cy + fy Y / Z, with fx and fy apart.
  Rig rig(config_from_text(kr5_yaml(
      "  scene: {backend: sim, kind: camera, width: 320, height: 240, fx: 300, fy: 250, cx: 150.5, cy: 119.5,\n"
      "          mount: {link: world, xyz: [1.0, -1.2, 0.9], look_at: [1.0, -0.2, 0.9]}}\n")));
  rig.activate();
  EXPECT_FALSE(rig.has_stereo());
  ASSERT_EQ(rig.camera_names(), std::vector<std::string>{"scene"});
  ASSERT_TRUE(rig.target_placer()->place({1.1, -0.2, 0.85}));
  CameraFrame frame;
  ASSERT_TRUE(rig.camera("scene").read(frame));
  ASSERT_EQ(frame.image.cols, 320);
  ASSERT_EQ(frame.image.rows, 240);
  const cv::Point2d c = blue_centroid(frame.image);
  EXPECT_NEAR(c.x, 150.5 + 300 * 0.1, 0.5);
  EXPECT_NEAR(c.y, 119.5 + 250 * 0.05, 0.5);
  EXPECT_EQ(frame.stamp.sequence, 0u);
  // Ground truth names the camera's optical frame and puts it where the mount says.
  GroundTruth* truth = rig.ground_truth();
  ASSERT_EQ(truth->camera_frame("scene"), "scene:optical");
  EXPECT_EQ(truth->camera_frame("nothing"), "");
  Eigen::Isometry3d optical;
  ASSERT_TRUE(truth->link_pose("scene:optical", optical));
  EXPECT_LT((optical.translation() - Eigen::Vector3d(1.0, -1.2, 0.9)).norm(), 1e-12);
  EXPECT_LT((optical.linear().col(2) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  // The next tick's frame is a new one.
  ASSERT_TRUE(rig.step());
  ASSERT_TRUE(rig.camera("scene").read(frame));
  EXPECT_EQ(frame.stamp.sequence, 1u);
  EXPECT_EQ(frame.stamp.time_ns, 40'000'000);
  rig.cleanup();
}

TEST(MonoCamera, AtTheLeftEyesPoseItSeesExactlyWhatTheLeftEyeSees) {
  // A pair centred at (1, -1.2, 0.9) looking along +y with baseline 0.1 has its left eye
  // 0.05 m along -x; a mono camera there with the same intrinsics draws the same image.
  const std::string intrinsics = "width: 160, height: 120, fx: 150, fy: 150, cx: 79.5, cy: 59.5";
  Rig rig(config_from_text(kr5_yaml(
      "  stereo: {backend: sim, " + intrinsics +
      ", mount: {link: world, xyz: [1.0, -1.2, 0.9], look_at: [1.0, -0.2, 0.9]}, baseline: 0.1}\n"
      "  twin_eye: {backend: sim, kind: camera, " + intrinsics +
      ", mount: {link: world, xyz: [0.95, -1.2, 0.9], look_at: [0.95, -0.2, 0.9]}}\n")));
  rig.activate();
  ASSERT_TRUE(rig.target_placer()->place({1.0, -0.2, 0.9}));
  for (int tick = 0; tick < 3; ++tick) {
    Observation obs;
    ASSERT_TRUE(rig.observe(obs));
    CameraFrame mono;
    ASSERT_TRUE(rig.camera("twin_eye").read(mono));
    EXPECT_EQ(cv::norm(obs.frame.left, mono.image, cv::NORM_INF), 0.0) << "tick " << tick;
    EXPECT_GT(cv::norm(obs.frame.right, mono.image, cv::NORM_L1), 0.0) << "the right eye is elsewhere";
    EXPECT_EQ(mono.stamp.time_ns, obs.frame.stamp.time_ns);
    ASSERT_TRUE(rig.arm().write(JointCommand::position({0.2 * tick, 0.4, -1.2, 0, 0.8, 0})));
    ASSERT_TRUE(rig.step());
  }
  rig.cleanup();
}

TEST(MonoCamera, OnALinkItMovesWithTheLinkAndAtAUrdfFrameItIsThatFrame) {
  Rig rig(config_from_text(
      kr5_yaml("  wrist: {backend: sim, kind: camera, width: 64, height: 48, mount: {link: palm, xyz: [0.1, 0, 0], "
               "rpy: [0, 1.5707963267948966, 0]}}\n"
               "  palm_cam: {backend: sim, kind: camera, width: 64, height: 48, frame: palm}\n")));
  rig.activate();
  ASSERT_TRUE(rig.arm().write(JointCommand::position({0.5, 0.3, -0.4, 0.2, 0.6, 0.3})));
  for (int t = 0; t < 40; ++t) ASSERT_TRUE(rig.step());
  GroundTruth* truth = rig.ground_truth();
  Eigen::Isometry3d palm, wrist, palm_cam;
  ASSERT_TRUE(truth->link_pose("palm", palm));
  ASSERT_TRUE(truth->link_pose(truth->camera_frame("wrist"), wrist));
  EXPECT_EQ(truth->camera_frame("palm_cam"), "palm");
  ASSERT_TRUE(truth->link_pose(truth->camera_frame("palm_cam"), palm_cam));
  // By hand: rpy (0, pi/2, 0) turns the optical z onto the palm's +x.
  EXPECT_LT((wrist.translation() - palm * Eigen::Vector3d(0.1, 0, 0)).norm(), 1e-9);
  EXPECT_LT((wrist.linear().col(2) - palm.linear().col(0)).norm(), 1e-9);
  EXPECT_LT((palm_cam.matrix() - palm.matrix()).norm(), 1e-12);
  // The default focal length scales with the width, as for the stereo camera.
  EXPECT_NEAR(rig.camera("wrist").spec().fx, 686.2 * 64 / 640, 1e-12);
  EXPECT_THAT([&] { rig.camera("elbow"); }, ::testing::ThrowsMessage<std::out_of_range>(HasSubstr("cameras: wrist, palm_cam")));
  rig.cleanup();
}

TEST(MonoCamera, BadSectionsAreRefusedNamingTheKey) {
  for (const auto& [section, key] : std::vector<std::pair<std::string, std::string>>{
           {"width: 64", "components.cam.frame"},
           {"frame: palm, mount: auto", "components.cam.mount"},
           {"frame: nowhere", "components.cam.frame"},
           {"mount: {link: nowhere, xyz: [0, 0, 1], rpy: [0, 0, 0]}", "components.cam.mount.link"},
           {"mount: {link: world, xyz: [0, 0, 1]}", "components.cam.mount"},
           {"mount: auto, baseline: 0.1", "components.cam.baseline"},
           {"mount: auto, fx: -3", "components.cam"},
           {"mount: auto, width: 0", "components.cam.width"}}) {
    Rig rig(config_from_text(kr5_yaml("  cam: {backend: sim, kind: camera, " + section + "}\n")));
    EXPECT_THAT([&] { rig.configure(); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr(key))) << section;
  }
  // A backend without mono cameras says so.
  Rig mock(config_from_text(mock_rig_yaml() + "  camera: {backend: mock}\n"));
  EXPECT_THAT([&] { mock.configure(); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("offers no (mono) cameras")));
}

}  // namespace
}  // namespace eyehand::rig::testing
