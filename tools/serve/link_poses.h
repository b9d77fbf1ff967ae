// Where the robot's links are, for the viewer's 3-D scene: the simulator's ground truth
// when the rig has one (it alone knows a base that is not welded to the world), else the
// forward kinematics of the joint states the rig measured, so a hardware rig, the twin
// and a recording move the same scene.
#pragma once

#include "model/kinematics.h"
#include "rig/observation.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::rig {
class GroundTruth;
}

namespace eyehand::serve {

class LinkPoser {
 public:
  // `home`: where joints no group measures stay (joint name -> rad or m, the rig file's
  // home:); any other such joint stays at 0, clamped into its limits. Throws
  // std::invalid_argument when `model` is null.
  LinkPoser(std::shared_ptr<const model::RobotModel> model, const std::vector<std::pair<std::string, double>>& home);

  const model::RobotModel& model() const { return kinematics_.model(); }

  // world_T_link for every link in model order, by forward kinematics from the groups'
  // measured positions; joints a group names that the model lacks are skipped (a group
  // may drive a device the URDF does not describe), and a group whose state has the
  // wrong size leaves its joints where they were.
  std::vector<Eigen::Isometry3d> from_joint_states(const std::vector<rig::GroupObservation>& joints,
                                                   const std::vector<std::pair<std::string, rig::JointGroupSpec>>& specs);
  // The same from the simulator: every link's pose as the ground truth has it; false
  // (and `poses` untouched) when it lacks one of the model's links.
  bool from_ground_truth(const rig::GroundTruth& truth, std::vector<Eigen::Isometry3d>& poses) const;

 private:
  model::Kinematics kinematics_;
  Eigen::VectorXd q_;  // the last joint vector, over the model's movable joints
};

}  // namespace eyehand::serve
