// The experiments' home posture of the shipped rig (assets/README.md, "Experiment
// joints"): the one place it is written down in code. The simulated rig starts there,
// the experiments hold the joints they do not move there, and tests pose the model
// there.
#pragma once

#include "model/robot_model.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::model {

// Joint name and position (rad, or m for the fingers) for every joint the home
// fixes; joints not listed are at 0.
inline const std::vector<std::pair<std::string, double>>& home_posture() {
  static const std::vector<std::pair<std::string, double>> home{
      {"arm_joint_3", M_PI / 2}, {"arm_joint_5", M_PI / 2}, {"arm_joint_6", -M_PI / 6},
      {"gripper_finger_left_joint", 0.02}, {"gripper_finger_right_joint", 0.02}};
  return home;
}

// The shipped rig's joint groups, the joints a rig file's arm, head and gripper take
// when it names none and the URDF has them all.
inline const std::vector<std::pair<std::string, std::vector<std::string>>>& shipped_joint_groups() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> groups{
      {"arm", {"arm_joint_1", "arm_joint_2", "arm_joint_3", "arm_joint_4", "arm_joint_5", "arm_joint_6", "arm_joint_7"}},
      {"head", {"head_pan_joint", "head_tilt_joint"}},
      {"gripper", {"gripper_finger_left_joint", "gripper_finger_right_joint"}}};
  return groups;
}

// The joints of the shipped group `group` when `robot` has every one of them, movable;
// empty otherwise (a foreign robot, or a group name we do not ship).
inline std::vector<std::string> shipped_group_joints(const std::string& group, const RobotModel& robot) {
  for (const auto& [name, joints] : shipped_joint_groups()) {
    if (name != group) continue;
    for (const auto& j : joints) {
      if (!robot.has_joint(j) || !robot.joints[robot.joint_index(j)].movable()) return {};
    }
    return joints;
  }
  return {};
}

// Position of `joint` at home (0 when the home does not fix it).
inline double home_position(const std::string& joint) {
  for (const auto& [name, q] : home_posture()) {
    if (name == joint) return q;
  }
  return 0.0;
}

}  // namespace eyehand::model
