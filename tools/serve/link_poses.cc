#include "tools/serve/link_poses.h"

#include "rig/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eyehand::serve {

namespace {

std::shared_ptr<const model::RobotModel> checked(std::shared_ptr<const model::RobotModel> model) {
  if (!model) throw std::invalid_argument("viewer: no robot model to pose");
  return model;
}

}  // namespace

LinkPoser::LinkPoser(std::shared_ptr<const model::RobotModel> model,
                     const std::vector<std::pair<std::string, double>>& home)
    : kinematics_(checked(std::move(model))), q_(Eigen::VectorXd::Zero(kinematics_.dof())) {
  for (const auto& [name, position] : home) {
    if (!kinematics_.model().has_joint(name)) continue;
    const int qi = kinematics_.q_index(kinematics_.model().joint_index(name));
    if (qi >= 0) q_[qi] = position;
  }
  q_ = kinematics_.clamp(q_);
}

std::vector<Eigen::Isometry3d> LinkPoser::from_joint_states(
    const std::vector<rig::GroupObservation>& joints,
    const std::vector<std::pair<std::string, rig::JointGroupSpec>>& specs) {
  const model::RobotModel& robot = kinematics_.model();
  for (const rig::GroupObservation& group : joints) {
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const auto& s) { return s.first == group.name; });
    if (spec == specs.end() || group.state.position.size() != spec->second.size()) continue;
    for (std::size_t i = 0; i < spec->second.size(); ++i) {
      const std::string& name = spec->second.joints[i].name;
      if (!robot.has_joint(name)) continue;
      const int qi = kinematics_.q_index(robot.joint_index(name));
      if (qi >= 0 && std::isfinite(group.state.position[i])) q_[qi] = group.state.position[i];
    }
  }
  return kinematics_.link_poses(q_);
}

bool LinkPoser::from_ground_truth(const rig::GroundTruth& truth, std::vector<Eigen::Isometry3d>& poses) const {
  const model::RobotModel& robot = kinematics_.model();
  std::vector<Eigen::Isometry3d> found(robot.links.size());
  for (std::size_t l = 0; l < robot.links.size(); ++l) {
    if (!truth.link_pose(robot.links[l].name, found[l])) return false;
  }
  poses = std::move(found);
  return true;
}

}  // namespace eyehand::serve
