// The red LED's blob centroid in rendered images against the pinhole model: over 100
// random camera poses with a free LED sphere, and (when the rig and kinematics are
// built) over 100 random arm and head poses of the real rig.
#include "sim/render/renderer.h"
#include "tests/sim/render/led_geometry.h"
#include "tests/sim/render/test_scenes.h"

#include <gtest/gtest.h>

#include <random>

#ifdef EYEHAND_RENDER_TEST_RIG
#include "tests/sim/render/rig_scene.h"
#endif

namespace eyehand::render {
namespace {

constexpr double kLedRadius = 0.012;
constexpr double kBudgetPx = 0.5;

Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

TEST(LedCentroid, MatchesThePinholeImageOfTheSphereOverRandomPoses) {
  // Non-square pixels and an off-centre principal point exercise every intrinsic.
  PinholeCamera cam;
  cam.fx = 690.0;
  cam.fy = 684.0;
  cam.cx = 317.3;
  cam.cy = 242.8;
  model::Link led;
  led.visuals.push_back(testing::sphere_visual(kLedRadius, {1, 0, 0, 1}, "led_red"));
  Renderer renderer(testing::model_with_links({led}));

  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> px(40.0, cam.width - 40.0), py(40.0, cam.height - 40.0);
  std::uniform_real_distribution<double> depth(0.3, 1.2), xy(-1.0, 1.0), height(0.5, 2.0);
  const Eigen::Matrix3d k_inv = cam.intrinsic_matrix().inverse();
  double worst = 0, worst_naive = 0, sum = 0;
  int done = 0;
  while (done < 100) {
    Eigen::Isometry3d world_T_optical = Eigen::Isometry3d::Identity();
    world_T_optical.linear() = random_rotation(rng).toRotationMatrix();
    world_T_optical.translation() = Eigen::Vector3d(xy(rng), xy(rng), height(rng));
    const Eigen::Vector3d p_optical = depth(rng) * (k_inv * Eigen::Vector3d(px(rng), py(rng), 1.0));
    const Eigen::Vector3d p_world = world_T_optical * p_optical;
    if (p_world.z() < 0.05) continue;  // keep it above the ground, which could hide it
    // Half the cases draw the LED as a model link, half as a marker.
    std::vector<Eigen::Isometry3d> links{Eigen::Isometry3d::Identity()};
    if (done % 2 == 0) {
      links[0].translation() = p_world;
      renderer.remove_marker("led");
    } else {
      links[0].translation() = Eigen::Vector3d(0, 0, -50);  // out of sight
      renderer.set_marker("led", p_world, kLedRadius, {1, 0, 0, 1}, true);
    }
    const cv::Mat image = renderer.render_color(cam, world_T_optical, links);
    const auto blob = testing::red_blob(image);
    ASSERT_TRUE(blob) << "pose " << done;
    ASSERT_FALSE(blob->touches_border);
    const Eigen::Vector2d expected = testing::sphere_image_centre(cam, world_T_optical, p_world, kLedRadius);
    const Eigen::Vector2d naive = *project(cam, world_T_optical, p_world);
    const double err = (blob->centroid - expected).norm();
    EXPECT_LT(err, kBudgetPx) << "pose " << done << " centroid " << blob->centroid.transpose()
                              << " expected " << expected.transpose() << " (" << blob->pixels << " px)";
    worst = std::max(worst, err);
    worst_naive = std::max(worst_naive, (expected - naive).norm());
    sum += err;
    ++done;
  }
  RecordProperty("worst_error_px", std::to_string(worst));
  std::printf("LED centroid vs ellipse centre: mean %.4f px, worst %.4f px; ellipse centre vs projected "
              "sphere centre: up to %.4f px\n", sum / done, worst, worst_naive);
}

#ifdef EYEHAND_RENDER_TEST_RIG
// The whole rig: random arm postures with the head fixating the hand LED (geometric
// look-at); every accepted pose has the LED fully visible in both eyes, i.e. its mask
// equals the mask of the LED drawn alone. Both eyes come from one render_stereo call.
TEST(LedCentroid, MatchesThePinholeImageOfTheRigHandLedOverRandomArmAndHeadPoses) {
  const testing::RigScene rig(testing::rig_urdf_path());
  const double led_radius = rig.model.links[rig.led_link].visuals.at(0).geometry.radius;
  model::RobotModel led_only = rig.model;
  for (std::size_t i = 0; i < led_only.links.size(); ++i) {
    if (static_cast<int>(i) != rig.led_link) led_only.links[i].visuals.clear();
  }
  Renderer renderer(rig.model);
  RenderOptions bare;
  bare.ground = false;
  Renderer led_renderer(led_only, bare);
  const auto cam = PinholeCamera::from_hfov(640, 480, 50.0 * M_PI / 180.0);

  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> joint(-1.2, 1.2), aim_jitter(-0.03, 0.03);
  const int dof = rig.kinematics->dof();
  int accepted = 0, tried = 0;
  double worst = 0, sum = 0;
  while (accepted < 100 && tried < 20000) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(dof);
    for (int j = 1; j <= 7; ++j) {
      q[rig.kinematics->q_index(rig.model.joint_index("arm_joint_" + std::to_string(j)))] = joint(rng);
    }
    const Eigen::Vector3d led = rig.led_position(q);
    // The LED sits between the fingers: skip, before rendering, postures whose gripper
    // does not face the head (the image test below is the real check).
    const Eigen::Isometry3d led_pose = rig.kinematics->link_pose(q, rig.led_link);
    const Eigen::Vector3d to_head = rig.kinematics->link_pose(q, rig.cyclops_link).translation() - led;
    if (to_head.norm() < 0.35 || to_head.norm() > 1.5 ||
        led_pose.linear().col(2).dot(to_head.normalized()) < std::cos(55.0 * M_PI / 180.0)) {
      continue;
    }
    // Fixate near (not exactly at) the LED so it also lands off the image centre.
    rig.aim_head(q, led + Eigen::Vector3d(aim_jitter(rng), aim_jitter(rng), aim_jitter(rng)));
    ++tried;
    const auto links = rig.kinematics->link_poses(q);
    const Eigen::Isometry3d& left = links[rig.left_link];
    const Eigen::Isometry3d& right = links[rig.right_link];
    const StereoImages full = renderer.render_stereo(cam, left, right, links);
    const StereoImages alone = led_renderer.render_stereo(cam, left, right, links);
    bool usable = true;
    for (const auto* pair : {&full, &alone}) {
      for (const cv::Mat* img : {&pair->left, &pair->right}) {
        const auto blob = testing::red_blob(*img);
        usable = usable && blob && !blob->touches_border;
      }
    }
    for (int eye = 0; eye < 2 && usable; ++eye) {
      const cv::Mat& a = eye == 0 ? full.left : full.right;
      const cv::Mat& b = eye == 0 ? alone.left : alone.right;
      for (int v = 0; v < a.rows && usable; ++v) {
        for (int u = 0; u < a.cols; ++u) {
          if (testing::is_led_red(a.at<cv::Vec3b>(v, u)) != testing::is_led_red(b.at<cv::Vec3b>(v, u))) {
            usable = false;  // partly hidden (by the gripper, say)
            break;
          }
        }
      }
    }
    if (!usable) continue;
    for (int eye = 0; eye < 2; ++eye) {
      const Eigen::Isometry3d& pose = eye == 0 ? left : right;
      const auto blob = testing::red_blob(eye == 0 ? full.left : full.right);
      const Eigen::Vector2d expected = testing::sphere_image_centre(cam, pose, led, led_radius);
      const double err = (blob->centroid - expected).norm();
      EXPECT_LT(err, kBudgetPx) << "pose " << accepted << (eye == 0 ? " left" : " right") << " centroid "
                                << blob->centroid.transpose() << " expected " << expected.transpose();
      worst = std::max(worst, err);
      sum += err;
    }
    ++accepted;
  }
  EXPECT_EQ(accepted, 100) << "only " << accepted << " of " << tried << " poses had the LED unoccluded";
  std::printf("rig hand LED: %d poses (%d tried), mean %.4f px, worst %.4f px\n", accepted, tried,
              sum / std::max(1, 2 * accepted), worst);
}
#endif

}  // namespace
}  // namespace eyehand::render
