// A rig file places the robot's fixed joints (fixed_joints:) and the experiments' held
// posture (home:) without editing the URDF: the simulator, the rig's model and a
// recording all see the same placement, and a bad one names its joint. (The hand-eye
// loop's use of home: is in tests/protocols/geometry_search_test.cc.)
#include "tests/rig/rig_test_support.h"

#include "model/kinematics.h"
#include "rig/load.h"
#include "rig/recording.h"
#include "tests/assets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::rig::testing {
namespace {

// The shipped rig's components under a head moved to (0.8, 1.6, 0.05), turned by -1.5 rad,
// and arm_joint_5 held at 0.25 rad.
std::string placed_rig_yaml(const std::string& fixed = "head_post_joint: {xyz: [0.8, 1.6, 0.05], rpy: [0, 0, -1.5]}",
                            const std::string& home = "arm_joint_5: 0.25") {
  return "name: placed\nmodel: \"" + test::kRigUrdf + "\"\nfixed_joints: {" + fixed + "}\nhome: {" + home +
         "}\n"
         "components:\n"
         "  arm: {backend: sim, joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4, arm_joint_5, arm_joint_6, arm_joint_7]}\n"
         "  head: {backend: sim, joints: [head_pan_joint, head_tilt_joint]}\n"
         "  stereo: {backend: sim, left_frame: camera_left_optical_frame, right_frame: camera_right_optical_frame}\n";
}

// Where the cameras' centre is: on the post's axis at the URDF's post, base and pan/tilt
// heights (1.37 + 0.06 + 0.12 m), whatever the pan and tilt.
const Eigen::Vector3d kCentre(0.8, 1.6, 0.05 + 1.37 + 0.06 + 0.12);

TEST(RigPlacement, TheSimulatorAndTheModelPlaceTheHeadAndStartAtTheHome) {
  Rig rig(config_from_text(placed_rig_yaml()));
  rig.activate();
  ASSERT_TRUE(rig.step());
  Eigen::Vector3d centre;
  ASSERT_TRUE(rig.ground_truth()->link_position("camera_optical_frame", centre));
  EXPECT_LT((centre - kCentre).norm(), 1e-9) << centre.transpose();
  // The rig's model (kinematics, viewers) has it too.
  const model::Kinematics k(rig.model());
  const auto poses = k.link_poses(Eigen::VectorXd::Zero(k.dof()));
  EXPECT_LT((poses[rig.model()->link_index("camera_optical_frame")].translation() - kCentre).norm(), 1e-9);
  const Eigen::Matrix3d post = poses[rig.model()->link_index("head_post")].linear();
  EXPECT_NEAR(std::atan2(post(1, 0), post(0, 0)), -1.5, 1e-12);
  // The arm starts at the file's home for arm_joint_5, the shipped home elsewhere.
  Observation obs;
  ASSERT_TRUE(rig.observe(obs));
  const auto& arm = obs.joint_state("arm");
  EXPECT_NEAR(arm.position[4], 0.25, 2e-3);
  EXPECT_NEAR(arm.position[2], M_PI / 2, 2e-3);
  rig.cleanup();
}

TEST(RigPlacement, ARecordingKeepsThePlacementForItsReplay) {
  TempDir dir("placement_record");
  RigConfig config = config_from_text(placed_rig_yaml());
  config.record_dir = dir.path() / "rec";
  {
    Rig rig(config);
    rig.activate();
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(rig.step());
    rig.deactivate();
  }
  const RigConfig replay = replay_rig_config(dir.path() / "rec");
  ASSERT_EQ(replay.fixed_joints.size(), 1u);
  EXPECT_EQ(replay.fixed_joints[0].first, "head_post_joint");
  EXPECT_TRUE(replay.fixed_joints[0].second.isApprox(config.fixed_joints[0].second, 0.0));
  const model::RobotModel m = load_model(replay, false);
  const model::Kinematics k(std::make_shared<model::RobotModel>(m));
  EXPECT_LT((k.link_poses(Eigen::VectorXd::Zero(k.dof()))[m.link_index("camera_optical_frame")].translation() - kCentre).norm(),
            1e-9);
}

TEST(RigPlacement, ABadPlacementNamesItsJoint) {
  auto message = [](const std::string& yaml) -> std::string {
    try {
      Rig rig(config_from_text(yaml));
      rig.configure();
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  };
  const std::string unknown = message(placed_rig_yaml("no_such_joint: {xyz: [0, 0, 0]}"));
  EXPECT_NE(unknown.find("'no_such_joint' is not a joint"), std::string::npos) << unknown;
  const std::string movable = message(placed_rig_yaml("head_pan_joint: {xyz: [0, 0, 0]}"));
  EXPECT_NE(movable.find("'head_pan_joint' is not a fixed joint"), std::string::npos) << movable;
  const std::string bad_key = message(placed_rig_yaml("head_post_joint: {xyz: [0, 0, 0], yaw: 1}"));
  EXPECT_NE(bad_key.find("yaw"), std::string::npos) << bad_key;
  const std::string bad_home = message(placed_rig_yaml("head_post_joint: {xyz: [1, 1, 0]}", "arm_joint_5: ninety"));
  EXPECT_NE(bad_home.find("arm_joint_5"), std::string::npos) << bad_home;
  const std::string unknown_home = message(placed_rig_yaml("head_post_joint: {xyz: [1, 1, 0]}", "no_such_joint: 0"));
  EXPECT_NE(unknown_home.find("no_such_joint"), std::string::npos) << unknown_home;
}

TEST(RigPlacement, EveryShippedRigFileReadsAndPlacesItsModel) {
  // Every rig file under assets/rigs parses, and those that name a model load it with the
  // file's fixed joints applied: a placement of a joint the URDF lacks, or that is not
  // fixed, fails here rather than in a user's run.
  int files = 0;
  std::set<std::string> placed;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(EYEHAND_ASSETS_DIR) + "/rigs")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const RigConfig config = load_rig_config(entry.path());
    if (config.model.empty() || !std::filesystem::exists(config.model)) continue;
    placed.insert(entry.path().filename().string());
    const model::RobotModel robot = load_model(config, false);
    for (const auto& [joint, origin] : config.fixed_joints) {
      EXPECT_TRUE(robot.joint(joint).origin.isApprox(origin, 1e-12)) << entry.path() << ": " << joint;
    }
  }
  EXPECT_GE(files, 10);
  for (const char* rig : {"sim.yaml", "sim_head_in_front.yaml", "sim_head_high.yaml", "sim_noisy.yaml", "sim_camera_noise.yaml",
                          "sim_icub_baseline.yaml", "sim_head_over_shoulder.yaml", "icub_like.yaml"})
    EXPECT_EQ(placed.count(rig), 1u) << rig << " was not loaded";
}

TEST(RigPlacement, APointingCubeIsReadAndABadOneNamesItsField) {
  const RigConfig placed = config_from_text(placed_rig_yaml() + "pointing_cube: {lo: [1.15, -0.35, 1], hi: [1.85, 0.35, 1.7]}\n");
  ASSERT_TRUE(placed.pointing_cube.has_value());
  EXPECT_EQ(placed.pointing_cube->lo, Eigen::Vector3d(1.15, -0.35, 1.0));
  EXPECT_EQ(placed.pointing_cube->hi, Eigen::Vector3d(1.85, 0.35, 1.7));
  EXPECT_FALSE(config_from_text(placed_rig_yaml()).pointing_cube.has_value()) << "absent: the experiment's own";
  auto message = [](const std::string& cube) -> std::string {
    try {
      config_from_text(placed_rig_yaml() + "pointing_cube: " + cube + "\n");
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  };
  for (const auto& [cube, names] : std::vector<std::pair<std::string, std::string>>{
           {"{lo: [1, 0, 1], hi: [2, 1, 1]}", "on z, lo 1.000000 m and hi 1.000000 m"},
           {"{lo: [2, 0, 1], hi: [1, 1, 2]}", "on x"},
           {"{lo: [1, 0, 1]}", "hi"},
           {"{lo: [1, 0, .nan], hi: [2, 1, 2]}", "lo"},
           {"{lo: [1, 0, 1], hi: [2, 1, 2], size: 3}", "size"},
           {"[1, 2]", "pointing_cube"}}) {
    const std::string m = message(cube);
    EXPECT_NE(m.find(names), std::string::npos) << cube << ": " << m;
    EXPECT_NE(m.find("pointing_cube"), std::string::npos) << cube << ": " << m;
  }
}

}  // namespace
}  // namespace eyehand::rig::testing
