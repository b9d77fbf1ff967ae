#include "model/robot_model.h"

#include <stdexcept>

namespace eyehand::model {

int RobotModel::link_index(const std::string& link_name) const {
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    if (links[i].name == link_name) return i;
  }
  throw std::out_of_range("robot '" + name + "' has no link '" + link_name + "'");
}

int RobotModel::joint_index(const std::string& joint_name) const {
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
    if (joints[i].name == joint_name) return i;
  }
  throw std::out_of_range("robot '" + name + "' has no joint '" + joint_name + "'");
}

bool RobotModel::has_link(const std::string& link_name) const {
  for (const Link& l : links) {
    if (l.name == link_name) return true;
  }
  return false;
}

bool RobotModel::has_joint(const std::string& joint_name) const {
  for (const Joint& j : joints) {
    if (j.name == joint_name) return true;
  }
  return false;
}

std::vector<int> RobotModel::movable_joints() const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
    if (joints[i].movable()) out.push_back(i);
  }
  return out;
}

void place_fixed_joints(RobotModel& robot, const FixedJointOrigins& origins) {
  for (const auto& [name, origin] : origins) {
    if (!robot.has_joint(name))
      throw std::invalid_argument("fixed_joints: '" + name + "' is not a joint of " + robot.source_file.string());
    Joint& joint = robot.joints[robot.joint_index(name)];
    if (joint.movable()) throw std::invalid_argument("fixed_joints: '" + name + "' is not a fixed joint");
    joint.origin = origin;
  }
}

}  // namespace eyehand::model
