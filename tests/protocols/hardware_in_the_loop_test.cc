// Hardware in the loop: a device's arm, here the mock backend loaded as a plugin as a
// vendor's driver would be, with the simulator's head and stereo camera. The simulator
// shows the plugin's measured arm (rig/joint_playback.h), so the rendered hand is where
// the device's joints put it, checked against the URDF's kinematics, and `track` keeps it
// fixated while the plugin's arm runs the stage-1 motion.
#include "model/kinematics.h"
#include "model/robot_model.h"
#include "model/core/units.h"
#include "rig/rig.h"
#include "rig/rig_config.h"
#include "tests/assets.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/tracking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

namespace eyehand::protocols {
namespace {

std::string hil_rig_yaml() {
  return std::string("name: hil\nseed: 1\ntick: 0.04\nplugin_path: [\"") + EYEHAND_PLUGIN_DIR +
         "\"]\nmodel: urdf/eyehand_rig.urdf\nbackends:\n  sim: {physics: {substeps: 10}, render: {noise_stddev: 0.0}}\n"
         "components:\n"
         "  arm: {backend: loaded_mock, time_constant: 0.06}\n"
         "  head: {backend: sim, joints: [head_pan_joint, head_tilt_joint]}\n"
         "  stereo: {backend: sim, left_frame: camera_left_optical_frame, right_frame: camera_right_optical_frame,\n"
         "           width: 320, height: 240, fx: 343.1, fy: 343.1, cx: 159.5, cy: 119.5}\n";
}

// Where the URDF's kinematics put the hand LED with the arm and head at `arm` and `head`
// (model joint names), the other joints at 0.
Eigen::Vector3d hand_led_by_kinematics(const std::vector<std::pair<std::string, double>>& joints) {
  model::ModelLoadOptions options;
  options.load_meshes = false;
  const auto robot = std::make_shared<const model::RobotModel>(model::load_urdf(test::kRigUrdf, options));
  const model::Kinematics kinematics(robot);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kinematics.dof());
  for (const auto& [joint, value] : joints) q[kinematics.q_index(robot->joint_index(joint))] = value;
  return kinematics.link_pose(q, robot->link_index("hand_led")).translation();
}

TEST(HardwareInTheLoop, TheRenderedHandFollowsThePluginsArmAndTrackFixatesIt) {
  rig::Rig rig(rig::parse_rig_config(hil_rig_yaml(), "hil.yaml", EYEHAND_ASSETS_DIR));
  rig.activate();
  ASSERT_NE(rig.ground_truth(), nullptr) << "the simulator's, not the mock's";
  HandEyeLoop loop(rig, experiment_hand_eye_config());
  TrackingConfig config;
  config.ticks = 40;
  config.warmup_ticks = 80;
  config.start = {-5 * kRadPerDeg, 70 * kRadPerDeg};
  const TrackingRun run = run_tracking(loop, config);
  const TrackingSummary& s = run.summary;
  ASSERT_TRUE(s.warmup_fixated) << "after " << s.warmup_ticks << " warm-up ticks";
  EXPECT_EQ(s.lost_ticks, 0);
  EXPECT_LT(s.rms_error_px, 4.0);
  double arm_lo = 1e9, arm_hi = -1e9, pan_lo = 1e9, pan_hi = -1e9, tilt_lo = 1e9, tilt_hi = -1e9;
  for (const TrackingSample& sample : run.samples) {
    ASSERT_TRUE(sample.status_ok) << "tick " << sample.tick;
    arm_lo = std::min(arm_lo, sample.arm[1]), arm_hi = std::max(arm_hi, sample.arm[1]);
    pan_lo = std::min(pan_lo, sample.pan_rad), pan_hi = std::max(pan_hi, sample.pan_rad);
    tilt_lo = std::min(tilt_lo, sample.tilt_rad), tilt_hi = std::max(tilt_hi, sample.tilt_rad);
  }
  // The head followed a hand that moved: the plugin's arm, as the simulator drew it (the
  // tracking trajectory turns this joint by about 3 degrees in 40 ticks).
  EXPECT_GT(arm_hi - arm_lo, 2 * kRadPerDeg);
  EXPECT_GT(std::max(pan_hi - pan_lo, tilt_hi - tilt_lo), 1 * kRadPerDeg);

  // The ground truth's hand is where the plugin's measured joints put it.
  rig::JointGroupState arm;
  ASSERT_TRUE(rig.arm().read(arm));
  std::vector<std::pair<std::string, double>> joints;
  for (std::size_t i = 0; i < arm.position.size(); ++i) joints.emplace_back(rig.arm().spec().joints[i].name, arm.position[i]);
  Eigen::Vector3d hand;
  ASSERT_TRUE(rig.ground_truth()->link_position("hand_led", hand));
  EXPECT_LT((hand - hand_led_by_kinematics(joints)).norm(), 1e-9);
  rig.cleanup();
}

// A joint the model does not have, two groups claiming one joint, or device limits wider
// than the URDF's are refused by name (the rig's model, no simulator needed).
TEST(HardwareInTheLoop, JointsTheModelLacksClaimedTwiceOrWiderThanItsLimitsAreRefused) {
  auto refusal = [](const std::string& components) {
    const std::string yaml = std::string("name: hil\nplugin_path: [\"") + EYEHAND_PLUGIN_DIR +
                             "\"]\nmodel: urdf/eyehand_rig.urdf\ncomponents:\n" + components;
    try {
      rig::Rig rig(rig::parse_rig_config(yaml, "hil.yaml", EYEHAND_ASSETS_DIR));
      rig.configure();
    } catch (const rig::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string arm = "  arm: {backend: loaded_mock, joints: [arm_joint_1, arm_joint_2], lower: [-1, -1], upper: [1, 1]}\n";
  EXPECT_EQ(refusal(arm), "");
  EXPECT_NE(refusal("  arm: {backend: loaded_mock, joints: [arm_joint_1, arm_joint_8], lower: [-1, -1], upper: [1, 1]}\n")
                .find("hil.yaml:5: components.arm: joint 'arm_joint_8' (backend loaded_mock) is not a movable joint of the model"),
            std::string::npos);
  EXPECT_NE(refusal(arm + "  head: {backend: mock, joints: [arm_joint_2], lower: [-1], upper: [1]}\n")
                .find("hil.yaml:6: components.head.joints: 'arm_joint_2' is listed in group 'arm' too"),  // found as the file is read
            std::string::npos);
  const std::string wide = refusal("  arm: {backend: loaded_mock, joints: [arm_joint_1], lower: [-170], upper: [170]}\n");
  EXPECT_NE(wide.find("hil.yaml:5: components.arm: joint 'arm_joint_1': the device's limits [-170, 170] rad ([-9740.28, "
                      "9740.28] deg) are wider than the model's [-2.96706, 2.96706] rad ([-170, 170] deg)"),
            std::string::npos)
      << wide;
  EXPECT_EQ(refusal("  arm: {backend: loaded_mock, joints: [arm_joint_1], lower: [-170], upper: [170], allow_wider_limits: true}\n"),
            "")
      << "allowed, with a warning";
}

}  // namespace
}  // namespace eyehand::protocols
