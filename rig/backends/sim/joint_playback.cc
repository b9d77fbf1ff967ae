#include "rig/backends/sim/joint_playback.h"

#include <algorithm>
#include <cmath>

namespace eyehand::rig::simb {

SimJointPlayback::SimJointPlayback(SimShared& shared) : shared_(shared) {}

std::vector<std::string> SimJointPlayback::showable_joints() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < shared_.movable.size(); ++i) {
    const int q = static_cast<int>(i);
    if (std::find(shared_.claimed.begin(), shared_.claimed.end(), q) == shared_.claimed.end())
      out.push_back(shared_.model().joints[shared_.movable[i]].name);
  }
  return out;
}

Status SimJointPlayback::show(const std::vector<std::string>& joints, const std::vector<double>& positions) {
  if (joints.size() != positions.size())
    return {StatusCode::kInvalidArgument, std::to_string(positions.size()) + " positions for " + std::to_string(joints.size()) + " joints"};
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (!std::isfinite(positions[k]))
      return {StatusCode::kInvalidArgument, "position of joint '" + joints[k] + "' is not finite"};
    const model::RobotModel& m = shared_.model();
    const auto it = m.has_joint(joints[k]) ? std::find(shared_.movable.begin(), shared_.movable.end(), m.joint_index(joints[k]))
                                           : shared_.movable.end();
    const int q = static_cast<int>(it - shared_.movable.begin());
    if (it == shared_.movable.end() || std::find(shared_.claimed.begin(), shared_.claimed.end(), q) != shared_.claimed.end())
      return {StatusCode::kInvalidArgument, "the simulator cannot show joint '" + joints[k] + "': not a joint of its model that it does not drive"};
    auto shown = std::find_if(shared_.shown.begin(), shared_.shown.end(), [&](const auto& s) { return s.first == q; });
    if (shown == shared_.shown.end()) {
      shared_.shown.emplace_back(q, positions[k]);
    } else {
      shown->second = positions[k];
    }
    shared_.targets[q] = positions[k];  // the physics' copy follows
  }
  if (!shared_.kinematics) shared_.kinematics = std::make_shared<const model::Kinematics>(shared_.world->shared_model());
  shared_.invalidate();
  ++shared_.scene_version;  // a frame of this tick already drawn shows the old posture
  return Status::ok();
}

std::vector<Eigen::Isometry3d> link_poses_showing(SimShared& shared) {
  const model::Kinematics& kinematics = *shared.kinematics;
  const sim::JointState& state = shared.joint_state();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kinematics.dof());
  for (std::size_t i = 0; i < shared.movable.size(); ++i) q[kinematics.q_index(shared.movable[i])] = state.position[static_cast<int>(i)];
  for (const auto& [index, position] : shared.shown) q[kinematics.q_index(shared.movable[index])] = position;
  return kinematics.link_poses(q);
}

}  // namespace eyehand::rig::simb
