#include "tools/protocols/pointing_teacher.h"

#include "tools/protocols/experiment_roles.h"

#include <cmath>
#include <stdexcept>

namespace eyehand::protocols {

void PointingTeacherConfig::validate() const {
  if (arm_joints.size() != kPointingArmJoints)
    throw std::invalid_argument("pointing teacher: arm_joints has " + std::to_string(arm_joints.size()) +
                                " names, expected " + std::to_string(kPointingArmJoints));
  if (home_posture.size() != arm_joints.size())
    throw std::invalid_argument("pointing teacher: home_posture has " + std::to_string(home_posture.size()) +
                                " angles, expected " + std::to_string(arm_joints.size()));
  for (double q : home_posture)
    if (!std::isfinite(q)) throw std::invalid_argument("pointing teacher: home_posture has a non-finite angle");
  if (!(reach_m > 0) || !std::isfinite(reach_m))
    throw std::invalid_argument("pointing teacher: reach_m = " + std::to_string(reach_m) + " must be > 0");
  if (!hand_offset.allFinite()) throw std::invalid_argument("pointing teacher: hand_offset is not finite");
  if (!(reach_radius_m > 0) || !std::isfinite(reach_radius_m))
    throw std::invalid_argument("pointing teacher: reach_radius_m = " + std::to_string(reach_radius_m) + " must be > 0");
  if (!(baseline_m > 0) || !std::isfinite(baseline_m))
    throw std::invalid_argument("pointing teacher: baseline_m = " + std::to_string(baseline_m) + " must be > 0");
  ik.validate();
}

PointingTeacher::PointingTeacher(std::shared_ptr<const model::RobotModel> robot, PointingTeacherConfig config)
    : config_(std::move(config)), model_(std::move(robot)) {
  config_.validate();
  if (!model_) throw std::invalid_argument("pointing teacher: the robot model is null");
  kinematics_ = std::make_unique<model::Kinematics>(model_);
  auto joint = [&](const std::string& name, const char* field) {
    if (!model_->has_joint(name))
      throw std::invalid_argument("pointing teacher: " + std::string(field) + " '" + name + "' is not a joint of " +
                                  model_->source_file.string());
    const int q = kinematics_->q_index(model_->joint_index(name));
    if (q < 0) throw std::invalid_argument("pointing teacher: " + std::string(field) + " '" + name + "' is fixed");
    return q;
  };
  for (const auto& name : config_.arm_joints) arm_q_.push_back(joint(name, "arm_joints"));
  if (!model_->has_link(config_.hand_link))
    throw std::invalid_argument("pointing teacher: hand_link '" + config_.hand_link + "' is not a link of " + model_->source_file.string());
  if (!model_->has_link(config_.camera_frame))
    throw std::invalid_argument("pointing teacher: camera_frame '" + config_.camera_frame + "' is not a link of " +
                                model_->source_file.string());
  hand_link_ = model_->link_index(config_.hand_link);
  joint(config_.shoulder_joint, "shoulder_joint");
  pan_q_ = joint(config_.pan_joint, "pan_joint");
  tilt_q_ = joint(config_.tilt_joint, "tilt_joint");
  camera_link_ = model_->link_index(config_.camera_frame);

  rest_ = Eigen::VectorXd::Zero(kinematics_->dof());
  for (const auto& [name, q] : config_.held) rest_[joint(name, "held")] = q;
  for (int i : arm_q_) rest_[i] = 0.0;
  rest_[pan_q_] = rest_[tilt_q_] = 0.0;
  const auto poses = kinematics_->link_poses(rest_);
  shoulder_ = poses[model_->joint(config_.shoulder_joint).child_link].translation();
  const Eigen::Isometry3d base = poses[model_->joint(config_.pan_joint).parent_link];
  head_base_world_inv_ = base.inverse();
  cyclopean_in_base_ = head_base_world_inv_ * poses[model_->link_index(config_.camera_frame)].translation();
  // The optical frame at rest in the head's base frame. One within 1e-6 of axis-aligned is
  // taken as exactly so: URDF rpy angles written to 8 decimals (1.57079633) do not move
  // the fixation angles' last bits.
  optical_in_base_ = base.linear().transpose() * poses[camera_link_].linear();
  const Eigen::Matrix3d snapped = optical_in_base_.array().round().matrix();
  if ((optical_in_base_ - snapped).cwiseAbs().maxCoeff() < 1e-6 && std::abs(snapped.determinant() - 1.0) < 1e-12)
    optical_in_base_ = snapped;
  // The head's signs from its joint axes in the optical frame at rest (gaze_signs).
  auto axis_in_optical = [&](const std::string& name) -> Eigen::Vector3d {
    const model::Joint& j = model_->joint(name);
    return optical_in_base_.transpose() * (base.linear().transpose() * (poses[j.child_link].linear() * j.axis));
  };
  try {
    head_signs_ = gaze_signs(axis_in_optical(config_.pan_joint), axis_in_optical(config_.tilt_joint));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("pointing teacher: ") + e.what());
  }

  start_ = Eigen::Map<const Eigen::VectorXd>(config_.home_posture.data(), kPointingArmJoints);
  if (config_.start_target.allFinite()) start_ = solve(config_.start_target).joints;
}

Eigen::VectorXd PointingTeacher::full_q(const Eigen::VectorXd& arm_joints) const {
  if (arm_joints.size() != kPointingArmJoints)
    throw std::invalid_argument("pointing teacher: " + std::to_string(arm_joints.size()) + " arm joint angles, expected 7");
  Eigen::VectorXd q = rest_;
  for (int i = 0; i < kPointingArmJoints; ++i) q[arm_q_[i]] = arm_joints[i];
  return q;
}

TeacherSolution PointingTeacher::solve(const Eigen::Vector3d& target_world) const {
  if (!target_world.allFinite()) throw std::invalid_argument("pointing teacher: target is not finite");
  TeacherSolution out;
  const Eigen::Vector3d d = target_world - shoulder_;
  const bool beyond = d.norm() > config_.reach_radius_m;
  out.aim = beyond ? Eigen::Vector3d(shoulder_ + d * (config_.reach_radius_m / d.norm())) : target_world;
  const model::IkResult ik = kinematics_->solve_position_ik(kinematics_->clamp(full_q(start_)), hand_link_,
                                                          config_.hand_offset, out.aim, arm_q_, config_.ik);
  out.joints.resize(kPointingArmJoints);
  for (int i = 0; i < kPointingArmJoints; ++i) out.joints[i] = ik.q[arm_q_[i]];
  out.hand = kinematics_->point_position(ik.q, hand_link_, config_.hand_offset);
  out.error_m = (target_world - out.hand).norm();
  out.aim_error_m = ik.error;
  out.iterations = ik.iterations;
  out.reached = !beyond && ik.converged;
  return out;
}

Eigen::Vector3d PointingTeacher::hand_position(const Eigen::VectorXd& arm_joints) const {
  return kinematics_->point_position(full_q(arm_joints), hand_link_, config_.hand_offset);
}

Eigen::Isometry3d PointingTeacher::camera_pose(double pan, double tilt) const {
  if (!std::isfinite(pan) || !std::isfinite(tilt))
    throw std::invalid_argument("pointing teacher: camera_pose of a non-finite head posture");
  Eigen::VectorXd q = rest_;
  q[pan_q_] = pan;
  q[tilt_q_] = tilt;
  return kinematics_->link_pose(q, camera_link_);
}

Eigen::MatrixXd PointingTeacher::hand_positions(const Eigen::MatrixXd& rows) const {
  if (rows.cols() != kPointingArmJoints)
    throw std::invalid_argument("pointing teacher: joint rows have " + std::to_string(rows.cols()) + " columns, expected 7");
  Eigen::MatrixXd out(rows.rows(), 3);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) out.row(i) = hand_position(rows.row(i).transpose()).transpose();
  return out;
}

Eigen::Vector3d PointingTeacher::fixating_head_posture(const Eigen::Vector3d& point_world) const {
  const Eigen::Vector3d p = head_base_world_inv_ * point_world - cyclopean_in_base_;
  const double r = p.norm();
  // The point in the optical frame the head has at pan = tilt = 0 (x right, y down, z
  // forward), turned by the paper's fixation angles with the signs of this model's axes.
  const Eigen::Vector2d turn = vision::FixationController::line_of_sight_correction(optical_in_base_.transpose() * p);
  return {head_signs_.pan_sign * turn[0], head_signs_.tilt_sign * turn[1],
          r > 0 ? vision::vergence_from_depth(r, config_.baseline_m) : M_PI};
}

Eigen::VectorXd PointingTeacher::lower_limits() const {
  Eigen::VectorXd out(kPointingArmJoints);
  for (int i = 0; i < kPointingArmJoints; ++i) out[i] = kinematics_->lower_limits()[arm_q_[i]];
  return out;
}

Eigen::VectorXd PointingTeacher::upper_limits() const {
  Eigen::VectorXd out(kPointingArmJoints);
  for (int i = 0; i < kPointingArmJoints; ++i) out[i] = kinematics_->upper_limits()[arm_q_[i]];
  return out;
}

}  // namespace eyehand::protocols
