// The red LED's blob centroid in rendered images against the pinhole model: over 100
// random camera poses with a free LED sphere, and (when the rig and kinematics are
// built) over 100 random arm and head poses of the real rig.
#include "sim/render/renderer.h"
#include "tests/sim/render/led_geometry.h"
#include "tests/sim/render/test_scenes.h"

#include <gtest/gtest.h>

#include <random>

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
  sim::Link led;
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

}  // namespace
}  // namespace eyehand::render
