// The teacher of the pointing experiment (SPEC 5): damped-least-squares inverse kinematics
// of the hand LED on all seven arm joints, from one fixed start posture, towards the
// triangulated ball. As the paper says, a target out of reach is projected onto the hull of
// the reachable space: onto the sphere of radius reach_radius_m around the shoulder, along
// the line from the shoulder to the ball, so the arm ends pointing at the ball. Also the forward kinematics the metrics need (hand position of any joint
// vector) and the head posture that fixates a point. Everything runs on the sim's Eigen
// kinematics of the URDF the rig uses; no simulator is involved.
#pragma once

#include "model/kinematics.h"
#include "model/robot_model.h"
#include "vision/fixation.h"

#include <Eigen/Core>

#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::protocols {

inline constexpr int kPointingArmJoints = 7;

struct PointingTeacherConfig {
  // Every name and length below comes from the rig's roles (pointing_teacher_config in
  // tools/protocols/experiment_roles.h); the defaults name nothing.
  // The arm joints the teacher moves, in the order of every joint vector of the experiment.
  std::vector<std::string> arm_joints;
  // The IK's first seed (rad, arm_joints order).
  std::vector<double> home_posture;
  // Every IK solve starts from one fixed posture: the solution, from home_posture, for this
  // point (world, m). From a posture that already points into the ball's cube the 7-joint
  // DLS solution is a smooth function of the target (on eyehand's arm, < 0.015 rad per
  // 5 mm over the cube; from its home it flips branch when the ball crosses the shoulder's
  // height). NaN: start from home.
  Eigen::Vector3d start_target = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  // The arm's reach (m) from the shoulder, and the radius (m) of the sphere around the
  // shoulder onto which out-of-reach targets are projected: a little inside the reach,
  // where the arm is not singular.
  double reach_m = 0.0;
  double reach_radius_m = 0.0;
  std::string hand_link;                                 // the point that reaches / points:
  Eigen::Vector3d hand_offset = Eigen::Vector3d::Zero();  // this point of hand_link (m)
  std::string shoulder_joint;  // its child frame's origin is the shoulder
  std::string pan_joint;
  std::string tilt_joint;
  std::string camera_frame;    // the cyclopean optical frame
  double baseline_m = 0.12;    // for the vergence of a fixating posture; the rig's stereo baseline
  // Where the robot's other joints are (the rig's home:, joint name -> rad or m; the rest
  // at 0): a bowed neck or a turned torso moves the eyes and the shoulder.
  std::vector<std::pair<std::string, double>> held;
  // A stretched arm is singular: more iterations than the library default let the
  // adaptive damping settle there.
  model::IkOptions ik{.damping = 0.05, .max_iterations = 400, .tolerance = 1e-4, .max_step = 0.2};
  // Throws std::invalid_argument naming the bad field and value.
  void validate() const;
};

struct TeacherSolution {
  Eigen::VectorXd joints;          // 7 arm joint angles (rad), arm_joints order
  Eigen::Vector3d hand{0, 0, 0};   // hand position at `joints` (world, m)
  Eigen::Vector3d aim{0, 0, 0};    // the IK's target: the ball, or its projection onto the reach sphere
  double error_m = 0.0;            // |ball - hand| (m): > 0 for a ball out of reach
  double aim_error_m = 0.0;        // |aim - hand| (m): the IK's residual
  int iterations = 0;
  bool reached = false;            // the ball itself was within reach and the IK converged on it
};

class PointingTeacher {
 public:
  // On the rig's robot (rig::load_model: its base pose included; meshes are not
  // needed). Throws std::invalid_argument for a null model, a bad config or a joint or
  // link the model does not have.
  explicit PointingTeacher(std::shared_ptr<const model::RobotModel> robot, PointingTeacherConfig config = {});

  // The IK posture for a world target (m). Throws std::invalid_argument for a non-finite target.
  TeacherSolution solve(const Eigen::Vector3d& target_world) const;
  // World position (m) of the hand for 7 arm joint angles (rad); the other joints at 0.
  // Throws std::invalid_argument on a wrong size.
  Eigen::Vector3d hand_position(const Eigen::VectorXd& arm_joints) const;
  // The same row by row: N x 7 -> N x 3.
  Eigen::MatrixXd hand_positions(const Eigen::MatrixXd& rows) const;
  // The shoulder (m, world): the shoulder joint's frame origin, which on an arm whose first
  // joints' axes meet there does not move with the arm.
  const Eigen::Vector3d& shoulder() const { return shoulder_; }
  // The head posture (pan, tilt, vergence; rad) whose cyclopean line of sight passes through
  // `point_world`: the paper's fixation angles of the point relative to the cyclopean
  // centre, in the optical frame the head has at pan = tilt = 0 (exact when both axes pass
  // through the cyclopean centre, as on a pan-tilt unit), with the signs of the model's
  // axes; vergence 2 atan(B / 2r).
  Eigen::Vector3d fixating_head_posture(const Eigen::Vector3d& point_world) const;
  // The cyclopean camera centre (m, world): on the pan and tilt axes, so it does not move
  // with the head. Distances "from the head" are measured from here.
  Eigen::Vector3d head_centre() const { return head_base_world_inv_.inverse() * cyclopean_in_base_; }
  // World pose of the cyclopean optical frame (camera_frame) at head pan and tilt (rad), by
  // forward kinematics of the URDF: where a rig without ground truth knows its eyes are.
  Eigen::Isometry3d camera_pose(double pan, double tilt) const;

  const model::RobotModel& model() const { return *model_; }
  const model::Kinematics& kinematics() const { return *kinematics_; }
  const PointingTeacherConfig& config() const { return config_; }
  // The fixed start posture of every solve (rad, 7).
  const Eigen::VectorXd& start_posture() const { return start_; }
  // Joint limits of the 7 arm joints (rad).
  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;

 private:
  Eigen::VectorXd full_q(const Eigen::VectorXd& arm_joints) const;

  PointingTeacherConfig config_;
  std::shared_ptr<const model::RobotModel> model_;
  std::unique_ptr<model::Kinematics> kinematics_;
  std::vector<int> arm_q_;  // index into the kinematics' q of each arm joint
  Eigen::VectorXd rest_;    // the kinematics' q with the held joints, the arm and head at 0
  int hand_link_ = -1;
  int camera_link_ = -1;
  int pan_q_ = -1, tilt_q_ = -1;  // index into the kinematics' q
  Eigen::Vector3d shoulder_{0, 0, 0};
  Eigen::VectorXd start_;
  Eigen::Isometry3d head_base_world_inv_ = Eigen::Isometry3d::Identity();  // world -> pan parent frame
  Eigen::Matrix3d optical_in_base_ = Eigen::Matrix3d::Identity();          // the rest optical frame in it
  Eigen::Vector3d cyclopean_in_base_{0, 0, 0};
  vision::FixationSigns head_signs_;  // from the model's pan and tilt axes (gaze_signs)
};

}  // namespace eyehand::protocols
