#include "model/kinematics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace eyehand::model {

void IkOptions::validate() const {
  auto bad = [](const std::string& field, double v) {
    throw std::invalid_argument("IkOptions." + field + " = " + std::to_string(v) + " is out of range");
  };
  if (!(damping >= 0)) bad("damping", damping);
  if (max_iterations < 1) bad("max_iterations", max_iterations);
  if (!(tolerance > 0)) bad("tolerance", tolerance);
  if (!(max_step > 0)) bad("max_step", max_step);
}

namespace {
const RobotModel& checked(const std::shared_ptr<const RobotModel>& model) {
  if (!model) throw std::invalid_argument("Kinematics: the robot model is null");
  return *model;
}
}  // namespace

Kinematics::Kinematics(std::shared_ptr<const RobotModel> model_ptr)
    : owner_(std::move(model_ptr)), model_(checked(owner_)), q_index_(model_.joints.size(), -1) {
  const RobotModel& model = model_;
  movable_ = model.movable_joints();
  lower_.resize(dof());
  upper_.resize(dof());
  for (int i = 0; i < dof(); ++i) {
    q_index_[movable_[i]] = i;
    lower_[i] = model.joints[movable_[i]].lower;
    upper_[i] = model.joints[movable_[i]].upper;
  }
}

void Kinematics::check_q(const Eigen::VectorXd& q) const {
  if (q.size() != dof()) {
    throw std::invalid_argument("Kinematics: q has " + std::to_string(q.size()) + " entries, the model '" +
                                model_.name + "' has " + std::to_string(dof()) + " movable joints");
  }
}

void Kinematics::check_link(int link) const {
  if (link < 0 || link >= static_cast<int>(model_.links.size())) {
    throw std::invalid_argument("Kinematics: link index " + std::to_string(link) + " is out of range");
  }
}

std::vector<int> Kinematics::chain(int link) const {
  check_link(link);
  std::vector<int> out;
  for (int l = link; model_.links[l].parent_joint >= 0; l = model_.joints[model_.links[l].parent_joint].parent_link) {
    const int qi = q_index_[model_.links[l].parent_joint];
    if (qi >= 0) out.insert(out.begin(), qi);
  }
  return out;
}

Eigen::VectorXd Kinematics::clamp(const Eigen::VectorXd& q) const {
  check_q(q);
  return q.cwiseMax(lower_).cwiseMin(upper_);
}

std::vector<Eigen::Isometry3d> Kinematics::link_poses(const Eigen::VectorXd& q) const {
  check_q(q);
  std::vector<Eigen::Isometry3d> poses(model_.links.size(), Eigen::Isometry3d::Identity());
  poses[model_.root_link] = model_.world_T_root;
  // Parents come before children in the model, so one pass suffices.
  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    const int j = model_.links[l].parent_joint;
    if (j < 0) continue;
    const Joint& joint = model_.joints[j];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    const int qi = q_index_[j];
    if (joint.type == JointType::kPrismatic) {
      motion.translation() = joint.axis * q[qi];
    } else if (joint.movable()) {
      motion.linear() = Eigen::AngleAxisd(q[qi], joint.axis).toRotationMatrix();
    }
    poses[l] = poses[joint.parent_link] * joint.origin * motion;
  }
  return poses;
}

Eigen::Isometry3d Kinematics::link_pose(const Eigen::VectorXd& q, int link) const {
  check_link(link);
  return link_poses(q)[link];
}

Eigen::Vector3d Kinematics::point_position(const Eigen::VectorXd& q, int link,
                                           const Eigen::Vector3d& point_in_link) const {
  return link_pose(q, link) * point_in_link;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> Kinematics::jacobian(const Eigen::VectorXd& q, int link,
                                                              const Eigen::Vector3d& point_in_link) const {
  check_link(link);
  const auto poses = link_poses(q);
  const Eigen::Vector3d p = poses[link] * point_in_link;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, dof());
  for (int l = link; model_.links[l].parent_joint >= 0;) {
    const int j = model_.links[l].parent_joint;
    const Joint& joint = model_.joints[j];
    const int qi = q_index_[j];
    if (qi >= 0) {
      // The joint's axis is fixed in the child frame, whose origin is the joint's.
      const Eigen::Vector3d axis = poses[l].linear() * joint.axis;
      if (joint.type == JointType::kPrismatic) {
        jac.col(qi).head<3>() = axis;
      } else {
        jac.col(qi).head<3>() = axis.cross(p - poses[l].translation());
        jac.col(qi).tail<3>() = axis;
      }
    }
    l = joint.parent_link;
  }
  return jac;
}

IkResult Kinematics::solve_position_ik(const Eigen::VectorXd& q0, int link, const Eigen::Vector3d& point_in_link,
                                       const Eigen::Vector3d& target_world, const std::vector<int>& active_joints,
                                       const IkOptions& options) const {
  options.validate();
  check_q(q0);
  check_link(link);
  std::vector<int> active = active_joints;
  if (active.empty()) {
    for (int i = 0; i < dof(); ++i) active.push_back(i);
  }
  for (int a : active) {
    if (a < 0 || a >= dof()) throw std::invalid_argument("solve_position_ik: active joint " + std::to_string(a) + " is out of range");
  }
  const int n = static_cast<int>(active.size());

  IkResult result;
  result.q = clamp(q0);
  // Levenberg-Marquardt flavour of DLS: a step is kept only when it lowers the error;
  // the damping then shrinks, else it grows and the step is retried. This walks an
  // out-of-reach target's stretched-out valley to its end instead of stalling in it.
  double lambda = options.damping;
  const double min_lambda = std::max(options.damping * 1e-3, 1e-6);
  constexpr double kMaxLambda = 1e3;
  Eigen::Vector3d error = target_world - point_position(result.q, link, point_in_link);
  for (; result.iterations < options.max_iterations && error.norm() > options.tolerance; ++result.iterations) {
    const auto full = jacobian(result.q, link, point_in_link);
    Eigen::Matrix<double, 3, Eigen::Dynamic> j(3, n);
    for (int k = 0; k < n; ++k) j.col(k) = full.col(active[k]).head<3>();
    const Eigen::Matrix3d jjt = j * j.transpose() + lambda * lambda * Eigen::Matrix3d::Identity();
    Eigen::VectorXd dq = j.transpose() * jjt.ldlt().solve(error);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    Eigen::VectorXd next = result.q;
    for (int k = 0; k < n; ++k) next[active[k]] += dq[k];
    next = clamp(next);
    const Eigen::Vector3d next_error = target_world - point_position(next, link, point_in_link);
    if (next_error.norm() < error.norm()) {
      result.q = next;
      error = next_error;
      lambda = std::max(lambda * 0.5, min_lambda);
    } else {
      lambda *= 4.0;
      if (lambda > kMaxLambda) break;  // no descent left: closest reachable posture
    }
  }
  result.error = error.norm();
  result.converged = result.error <= options.tolerance;
  return result;
}

}  // namespace eyehand::model
