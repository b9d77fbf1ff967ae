// The rig the viewer's tests serve: eyehand's own robot in the simulator with a small
// stereo pair (320 x 240, the default rig's field of view) and one mono camera beside the
// arm, so that a tick renders quickly.
#pragma once

#include "tests/assets.h"

#include "rig/rig.h"
#include "rig/rig_config.h"

#include <filesystem>
#include <memory>
#include <string>

namespace eyehand::serve::testing {

inline std::string viewer_rig_yaml(const std::string& extra = "") {
  return "name: viewer_test\n"
         "seed: 1\n"
         "model: \"" + test::kRigUrdf + "\"\n"
         "fixed_joints:\n"
         "  head_post_joint: {xyz: [1.0, 1.8, 0.05], rpy: [0, 0, -1.7736]}\n"
         "home: {arm_joint_5: 0.0}\n" + extra +
         "backends:\n"
         "  sim: {physics: {substeps: 10}, render: {noise_stddev: 0.0, msaa_samples: 0}}\n"
         "components:\n"
         "  arm: {backend: sim, joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4, arm_joint_5, arm_joint_6, arm_joint_7]}\n"
         "  head: {backend: sim, joints: [head_pan_joint, head_tilt_joint]}\n"
         "  gripper: {backend: sim, joints: [gripper_finger_left_joint, gripper_finger_right_joint]}\n"
         "  stereo: {backend: sim, left_frame: camera_left_optical_frame, right_frame: camera_right_optical_frame,\n"
         "           width: 320, height: 240, fx: 343.1, fy: 343.1, cx: 159.5, cy: 119.5}\n"
         "  scene: {backend: sim, kind: camera, width: 320, height: 240, fx: 240, fy: 240, cx: 159.5, cy: 119.5,\n"
         "          mount: {link: world, xyz: [2.6, -1.6, 1.7], look_at: [0.6, 0.0, 1.0]}}\n";
}

inline std::unique_ptr<rig::Rig> viewer_rig(const std::string& extra = "") {
  return std::make_unique<rig::Rig>(
      rig::parse_rig_config(viewer_rig_yaml(extra), "viewer_test.yaml", std::filesystem::current_path()));
}

}  // namespace eyehand::serve::testing
