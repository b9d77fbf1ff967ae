// Forward kinematics, Jacobians and damped-least-squares position IK in Eigen, built
// from the same RobotModel as the physics, with no physics engine in sight (a hardware
// rig and the pointing teacher use it too). Stateless after construction: every call
// takes the joint vector q (radians / metres) over RobotModel::movable_joints() in
// model order, and the root link's frame is the world frame.
#pragma once

#include "model/robot_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace eyehand::model {

struct IkOptions {
  // Initial DLS damping lambda (m) in dq = J^T (J J^T + lambda^2 I)^-1 e; it adapts
  // (Levenberg-Marquardt): halved after a step that lowers the error, quadrupled and
  // the step retried after one that does not.
  double damping = 0.05;
  int max_iterations = 200;
  double tolerance = 1e-4;     // position error (m) at which the solve stops as converged
  double max_step = 0.2;       // largest change of any joint per iteration (rad or m)
  void validate() const;       // throws std::invalid_argument naming the bad field
};

struct IkResult {
  Eigen::VectorXd q;            // over all movable joints; inactive joints keep q0
  double error = 0.0;           // |target - point| at q (m)
  int iterations = 0;           // Jacobian evaluations
  bool converged = false;       // error <= tolerance
};

class Kinematics {
 public:
  // Shares ownership of `model`, so a Kinematics never outlives its model (built from a
  // temporary, it keeps the temporary alive). Throws std::invalid_argument when null.
  explicit Kinematics(std::shared_ptr<const RobotModel> model);

  const RobotModel& model() const { return model_; }
  const std::shared_ptr<const RobotModel>& shared_model() const { return owner_; }
  int dof() const { return static_cast<int>(movable_.size()); }
  // Position in q of model joint `joint`, or -1 for a fixed joint.
  int q_index(int joint) const { return q_index_[joint]; }
  // Joint limits over q (continuous joints: -inf, +inf).
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  // Indices into q of the movable joints between the root and `link`, root first.
  std::vector<int> chain(int link) const;
  // q clamped into the joint limits.
  Eigen::VectorXd clamp(const Eigen::VectorXd& q) const;

  // world_T_link for every link, in model order. Throws std::invalid_argument when
  // q.size() != dof().
  std::vector<Eigen::Isometry3d> link_poses(const Eigen::VectorXd& q) const;
  Eigen::Isometry3d link_pose(const Eigen::VectorXd& q, int link) const;
  // World position of a point given in a link's frame (m).
  Eigen::Vector3d point_position(const Eigen::VectorXd& q, int link, const Eigen::Vector3d& point_in_link) const;

  // Geometric Jacobian of a point fixed to `link`: rows 0-2 linear velocity (m/s), rows
  // 3-5 angular velocity (rad/s), in the world frame; one column per movable joint, zero
  // for joints not between the root and `link`.
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Eigen::VectorXd& q, int link,
                                                    const Eigen::Vector3d& point_in_link) const;

  // Moves `point_in_link` of `link` to `target_world` (m) by damped least squares over
  // `active_joints` (indices into q; empty: all), clamping every iterate into the joint
  // limits. An unreachable target ends at the closest reachable posture (the chain
  // stretched toward the target). Throws std::invalid_argument on sizes/indices.
  IkResult solve_position_ik(const Eigen::VectorXd& q0, int link, const Eigen::Vector3d& point_in_link,
                             const Eigen::Vector3d& target_world, const std::vector<int>& active_joints,
                             const IkOptions& options = {}) const;

 private:
  void check_q(const Eigen::VectorXd& q) const;
  void check_link(int link) const;

  std::shared_ptr<const RobotModel> owner_;
  const RobotModel& model_;    // *owner_, named for brevity in the algorithms
  std::vector<int> movable_;   // model joint index per q entry
  std::vector<int> q_index_;   // per model joint
  Eigen::VectorXd lower_, upper_;
};

}  // namespace eyehand::model
