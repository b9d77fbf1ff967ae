// The world of a rig file (scene:, base:) on the simulated rig: base: auto stands a bare
// humanoid on its soles, the scene's objects are simulated, in the ground truth and in
// the cameras' images where the pinhole model puts them, and bad sections are named.
// Expected values are closed forms of the geometry (the fixture's sole depth, a box's
// half height, a pinhole projection).
#include "tests/rig/rig_test_support.h"

#include "rig/scene_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <string>

namespace eyehand::rig::testing {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;

const std::string kHumanoid = std::string(EYEHAND_TEST_FIXTURES) + "/rig/humanoid.urdf";
constexpr double kSoleDepth = 0.925;  // m, the fixture's soles below its pelvis at q = 0

std::string humanoid_yaml(const std::string& top) {
  return "name: humanoid\nmodel: \"" + kHumanoid + "\"\n" + top +
         "components:\n"
         "  arm: {backend: sim, joints: [left_hip, left_knee, left_ankle, right_hip, right_knee, right_ankle]}\n";
}

std::vector<std::string> physics_warnings(const Rig& rig) {
  const auto info = nlohmann::json::parse(rig.backend_info_json());
  return info.at("sim").at("physics_warnings").get<std::vector<std::string>>();
}

Eigen::Vector3d position(Rig& rig, const std::string& link) {
  Eigen::Vector3d p = Eigen::Vector3d::Constant(NAN);
  EXPECT_TRUE(rig.ground_truth()->link_position(link, p)) << link;
  return p;
}

TEST(WorldRig, BaseAutoStandsABareHumanoidOnItsSoles) {
  Rig rig(config_from_text(humanoid_yaml("base: auto\n")));
  rig.configure();
  // The simulator's height is the rig's base from then on (the model, recordings).
  EXPECT_NEAR(rig.config().base.translation().z(), kSoleDepth, 1e-9);
  EXPECT_NEAR(rig.model()->world_T_root.translation().z(), kSoleDepth, 1e-9);
  for (const std::string& w : physics_warnings(rig)) EXPECT_THAT(w, ::testing::Not(HasSubstr("floor"))) << w;
  rig.activate();
  for (int t = 0; t < 50; ++t) ASSERT_TRUE(rig.step());  // 2 s
  // The ankles stay a sole's height (0.05 m) above the floor: it stands, on its feet.
  EXPECT_NEAR(position(rig, "left_foot").z(), 0.05, 1e-3);
  EXPECT_NEAR(position(rig, "right_foot").z(), 0.05, 1e-3);
  EXPECT_NEAR(position(rig, "pelvis").z(), kSoleDepth, 1e-9);
}

TEST(WorldRig, ABareHumanoidAtTheOriginIsNamedAsInsideTheFloor) {
  Rig rig(config_from_text(humanoid_yaml("")));  // as a bare URDF: fixed at the origin, where the URDF puts it
  rig.configure();
  EXPECT_THAT(physics_warnings(rig), Contains(AllOf(HasSubstr("left_foot"), HasSubstr("inside the floor"))));
}

TEST(WorldRig, SceneObjectsAreSimulatedAndInTheGroundTruth) {
  Rig rig(config_from_text(humanoid_yaml(
      "base: auto\n"
      "scene:\n"
      "  floor: {friction: 0.8, restitution: 0.0}\n"
      "  objects:\n"
      "    table: {box: [0.6, 0.6, 0.7], xyz: [1.2, 0, 0.35]}\n"
      "    crate: {box: [0.2, 0.2, 0.1], xyz: [1.2, 0.1, 1.0], mass: 0.5, rgba: [0.9, 0.5, 0.1, 1]}\n"
      "    ball:  {sphere: 0.05, xyz: [-1.0, 0.0, 0.3], mass: 0.1}\n"
      "    ghost: {cylinder: [0.05, 0.2], xyz: [0.0, -1.0, 0.5], mass: 1, collide: false}\n")));
  rig.activate();
  for (int t = 0; t < 40; ++t) ASSERT_TRUE(rig.step());  // 1.6 s
  EXPECT_NEAR(position(rig, "table").z(), 0.35, 1e-12);     // static
  EXPECT_NEAR(position(rig, "crate").z(), 0.7 + 0.05, 1e-3);  // on the table
  EXPECT_NEAR(position(rig, "ball").z(), 0.05, 1e-3);        // on the floor
  EXPECT_LT(position(rig, "ghost").z(), -5.0);               // through everything: 0.5 - g/2 1.6^2
  const std::vector<std::string> names = rig.ground_truth()->link_names();
  EXPECT_THAT(names, Contains("crate"));
  Eigen::Vector3d nowhere;
  EXPECT_THAT(rig.ground_truth()->link_position("nothing", nowhere).to_string(), HasSubstr("no such object"));
}

TEST(WorldRig, ACameraSeesAnObjectWhereThePinholeModelPutsIt) {
  // Looking along world +x from (-2, 0, 0.5): optical x is world -y, y is world -z. A red
  // cube at (0, -0.3, 0.6) is X = 0.3, Y = -0.1, Z = 2 - 0.1 (its near face) m away.
  Rig rig(config_from_text(humanoid_yaml(
      "base: auto\n"
      "backends: {sim: {render: {ground: false}}}\n"
      "scene:\n"
      "  objects:\n"
      "    cube: {box: [0.2, 0.2, 0.2], xyz: [0, -0.3, 0.6], rgba: [1, 0, 0, 1]}\n") +
      "  eye: {backend: sim, kind: camera, width: 160, height: 120, fx: 100, fy: 100, cx: 79.5, cy: 59.5,\n"
      "        mount: {link: world, xyz: [-2, 0, 0.5], look_at: [0, 0, 0.5]}}\n"));
  rig.activate();
  CameraFrame frame;
  ASSERT_TRUE(rig.camera("eye").read(frame));
  cv::Mat red;
  cv::inRange(frame.image, cv::Scalar(0, 0, 120), cv::Scalar(80, 80, 255), red);
  const cv::Moments m = cv::moments(red, true);
  ASSERT_GT(m.m00, 20) << "the cube is not in the image";
  // The face's centre projects to u = cx + fx X / Z, v = cy + fy Y / Z.
  EXPECT_NEAR(m.m10 / m.m00, 79.5 + 100 * 0.3 / 1.9, 1.0);
  EXPECT_NEAR(m.m01 / m.m00, 59.5 - 100 * 0.1 / 1.9, 1.0);
}

// A textured box: its image on the face the camera sees, the image's left half (red)
// on the side the image's u starts. Looking along +x from (-2, 0, 0.5) at the face x = -0.1
// of a 0.2 m box at (0, -0.3, 0.6): that face's u runs along world -y from y = -0.2, so the
// red half covers optical X = 0.2 to 0.3 m and the green half 0.3 to 0.4 m, at Z = 1.9 m.
TEST(WorldRig, ATexturedBoxShowsItsImageWhereThePinholeModelPutsIt) {
  TempDir tmp("texture");
  cv::Mat image(32, 64, CV_8UC3, cv::Scalar(0, 0, 255));
  image(cv::Rect(32, 0, 32, 32)).setTo(cv::Scalar(0, 255, 0));
  ASSERT_TRUE(cv::imwrite((tmp.path() / "halves.png").string(), image));
  Rig rig(config_from_text(humanoid_yaml(
      "base: auto\n"
      "backends: {sim: {render: {ground: false}}}\n"
      "scene:\n"
      "  objects:\n"
      "    cube: {box: [0.2, 0.2, 0.2], xyz: [0, -0.3, 0.6], texture: \"" + (tmp.path() / "halves.png").string() + "\"}\n") +
      "  eye: {backend: sim, kind: camera, width: 160, height: 120, fx: 100, fy: 100, cx: 79.5, cy: 59.5,\n"
      "        mount: {link: world, xyz: [-2, 0, 0.5], look_at: [0, 0, 0.5]}}\n"));
  rig.activate();
  CameraFrame frame;
  ASSERT_TRUE(rig.camera("eye").read(frame));
  auto centre_of = [&](const cv::Scalar& lo, const cv::Scalar& hi) {
    cv::Mat mask;
    cv::inRange(frame.image, lo, hi, mask);
    const cv::Moments m = cv::moments(mask, true);
    EXPECT_GT(m.m00, 5);
    return cv::Point2d(m.m10 / std::max(m.m00, 1.0), m.m01 / std::max(m.m00, 1.0));
  };
  const cv::Point2d red = centre_of({0, 0, 100}, {90, 90, 255}), green = centre_of({0, 100, 0}, {90, 255, 90});
  EXPECT_NEAR(red.x, 79.5 + 100 * 0.25 / 1.9, 1.0);
  EXPECT_NEAR(green.x, 79.5 + 100 * 0.35 / 1.9, 1.0);
  EXPECT_NEAR(red.y, 59.5 - 100 * 0.1 / 1.9, 1.0);
  EXPECT_NEAR(green.y, 59.5 - 100 * 0.1 / 1.9, 1.0);
}

// The target as a body that collides: a plate dropped on the placed ball rests on it;
// without collisions the same plate falls to the floor.
TEST(WorldRig, ATargetBodyThatCollidesHoldsWhatFallsOnIt) {
  auto plate_height_after_drop = [&](bool collide) {
    Rig rig(config_from_text(humanoid_yaml(
        "base: auto\n"
        "backends: {sim: {target: {radius: 0.05, body: true, collide: " + std::string(collide ? "true" : "false") + "}}}\n"
        "scene: {objects: {plate: {box: [0.3, 0.3, 0.02], xyz: [1.0, 1.0, 0.6], mass: 0.2}}}\n")));
    rig.activate();
    EXPECT_TRUE(rig.target_placer()->place({1.0, 1.0, 0.3}));
    for (int t = 0; t < 15; ++t) EXPECT_TRUE(rig.step());  // 0.6 s
    return position(rig, "plate").z();
  };
  EXPECT_NEAR(plate_height_after_drop(true), 0.3 + 0.05 + 0.01, 3e-3);  // on the ball's top
  EXPECT_NEAR(plate_height_after_drop(false), 0.01, 1e-3);             // on the floor
}

TEST(WorldRig, BadScenesAndBasesAreRefusedNamingTheKey) {
  auto error = [](const std::string& top) {
    try {
      Rig rig(config_from_text(humanoid_yaml(top)));
      rig.configure();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(error("base: floating\n"), HasSubstr("base: unknown mode 'floating' (fixed, free, auto)"));
  EXPECT_THAT(error("base: {xyz: [0, 0, 1], mode: sideways}\n"), HasSubstr("base.mode: unknown mode"));
  EXPECT_THAT(error("scene: {objects: {a: {xyz: [0, 0, 1]}}}\n"), HasSubstr("scene.objects.a: object 'a' has no shape"));
  EXPECT_THAT(error("scene: {objects: {a: {box: [1, 1, 1], sphere: 1}}}\n"), HasSubstr("one shape; this one has box and sphere"));
  EXPECT_THAT(error("scene: {objects: {a: {box: [1, 0, 1]}}}\n"), HasSubstr("scene.objects.a.box: every edge must be > 0 m"));
  EXPECT_THAT(error("scene: {objects: {a: {sphere: 0.1, mass: -1}}}\n"), HasSubstr("scene.objects.a.mass: must be >= 0 kg"));
  EXPECT_THAT(error("scene: {objects: {a: {mesh: no_such.obj}}}\n"), HasSubstr("scene.objects.a.mesh: no such file"));
  EXPECT_THAT(error("scene: {objects: {a: {sphere: 0.1, colour: red}}}\n"), HasSubstr("scene.objects.a.colour: unknown key"));
  EXPECT_THAT(error("scene: {objects: [ {sphere: 0.1} ]}\n"), HasSubstr("scene.objects: expected a map"));
  EXPECT_THAT(error("scene: {floor: {restitution: 2}}\n"), HasSubstr("scene.floor.restitution: must be in [0, 1]"));
  EXPECT_THAT(error("scene: {objects: {left_foot: {sphere: 0.1, xyz: [2, 0, 1]}}}\n"),
              HasSubstr("scene.objects.left_foot: is also a link of the robot's URDF"));
  EXPECT_THAT(error("scene: {objects: {a: {urdf: \"" + kHumanoid + "\", scale: [1, 1, 1]}}}\n"),
              HasSubstr("scene.objects.a.scale: only a mesh is scaled"));
  EXPECT_THAT(error("scene: {objects: {a: {sphere: 0.1, texture: x.png}}}\n"), HasSubstr("scene.objects.a.texture: only a box"));
  EXPECT_THAT(error("scene: {objects: {a: {box: [1, 1, 1], texture: no_such.png}}}\n"),
              HasSubstr("scene.objects.a.texture: no such file"));
}

TEST(WorldRig, AUrdfObjectIsRigidAtItsZeroPostureAndAMeshObjectLoads) {
  // The humanoid fixture as a static statue beside the robot: its pelvis at (2, 0, 0.925)
  // puts its soles on the floor, where it stands without a warning.
  const std::string mesh = std::string(EYEHAND_ASSETS_DIR) + "/meshes/arm_link_1.obj";
  Rig rig(config_from_text(humanoid_yaml("base: auto\nscene:\n  objects:\n    statue: {urdf: \"" + kHumanoid +
                                         "\", xyz: [2, 0, 0.925]}\n    part: {mesh: \"" + mesh +
                                         "\", scale: [2, 2, 2], xyz: [-2, 0, 1], mass: 0.2}\n")));
  rig.activate();
  ASSERT_TRUE(rig.step());
  EXPECT_NEAR(position(rig, "statue").z(), 0.925, 1e-9);
  EXPECT_LT(position(rig, "part").z(), 1.0);  // falling
  for (const std::string& w : physics_warnings(rig)) EXPECT_THAT(w, ::testing::Not(HasSubstr("statue"))) << w;
}

}  // namespace
}  // namespace eyehand::rig::testing
