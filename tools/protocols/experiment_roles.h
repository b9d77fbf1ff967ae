// From a rig's roles (its file's `experiments:` section, rig/experiment_roles.h) and its
// robot model to what the protocols take: which joints move and which are held where,
// the experiments' ranges, the hand marker, the fixation signs of the gaze chain, and the
// pointing teacher's arm. Nothing of eyehand's own robot is assumed here: a rig without
// the section gets the built-in roles of eyehand's robot (rig::shipped_experiment_roles).
#pragma once

#include "model/robot_model.h"
#include "rig/experiment_roles.h"
#include "rig/rig.h"
#include "tools/protocols/pointing_teacher.h"
#include "vision/fixation.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace eyehand::protocols {

// The arm is at its commanded posture when every experiment joint is within this (rad,
// about 0.17 deg) of it: the protocols wait for it before they measure.
inline constexpr double kArmArrivedRad = 0.003;

// Which arm joints the experiments move (the paper's "joint 0, shoulder" and "joint 1,
// elbow") and where the others are held, and the gaze joints. Empty names: the rig's
// roles (tools/protocols/experiment_roles.h), which the HandEyeLoop then takes whole.
struct ExperimentJoints {
  std::string arm_group = "arm";
  std::string joint0;
  std::string joint1;
  // Arm posture (rad) for every arm joint in the arm group's order; empty: all zero but
  // the experiment joints. The experiment joints' entries are overwritten each tick.
  std::vector<double> home;
  // Finger opening (m) held by the gripper group, when the rig has one: half open keeps
  // the fingers clear of the cameras' view of the hand LED (assets/README.md).
  double gripper_opening = 0.02;
  std::string gaze_group = "head";
  std::string pan_joint;
  std::string tilt_joint;
  std::string vergence_joint;  // empty: none; else held at vergence_hold (rad)
  double vergence_hold = 0.0;
  bool named() const { return !joint0.empty(); }
  void validate() const;
};

struct RigRoles {
  rig::ExperimentRoles named;  // as the rig file (or the built-in roles) names them
  // The experiment and gaze joints; home: every joint of the arm group, in its order (rad):
  // the roles' arm home (else the built-in home of eyehand's robot by name,
  // model/home_posture.h), with the rig file's home: over it.
  ExperimentJoints joints;
  std::vector<std::string> arm_group_joints;
  rig::JointRange stage1, stage2;  // rad
  Eigen::Vector2d stage1_start{0, 0};
  Eigen::Vector2d gaze_start{0, 0};  // (pan, tilt) rad
  // From the gaze joints' axes relative to the optical frame (+1, +1 on a rig without a model).
  vision::FixationSigns signs;
  double marker_radius_m = 0.0;  // 0: no size check
  double target_radius_m = 0.0;
};

// A rig file's home (RigConfig::home, joint name -> position) over `home`, the
// positions of `joints` in that order: the file's entries replace theirs by name, the
// others stay.
void apply_rig_home(std::vector<double>& home, const std::vector<std::string>& joints,
                    const std::vector<std::pair<std::string, double>>& rig_home);

// Throws std::runtime_error listing everything the hand-eye experiments (track, train,
// evaluate, reach, reproduce) need that `rig` lacks: an arm group with the experiment
// joints, a gaze group with pan and tilt, a stereo camera and, when the rig names a
// model, the hand marker's link; and what the rig has instead.
void require_hand_eye_rig(rig::Rig& rig, const ExperimentJoints& joints, const std::string& marker_link);

// Checks the roles against `rig` (configured or active): its joint groups and, when it
// names a model, the model's joints and links, and that the gaze chain can fixate (its
// axes not parallel, neither along the line of sight, pan turning the view sideways and
// tilt up and down, the cameras moved by both). Fills what the roles leave to the model:
// the marker's radius (its link's sphere), the ranges (the middle half of the joint
// limits), the start (mid-range). Throws rig::ConfigError naming experiments.KEY (built-in
// roles: std::invalid_argument, or require_hand_eye_rig's list of what is missing).
RigRoles resolve_roles(rig::Rig& rig);

// The signs of a gaze chain from its pan and tilt axes in the cyclopean optical frame
// (x right, y down, z forward). Throws std::invalid_argument saying which axis cannot
// turn the line of sight its way, or that the two are parallel.
vision::FixationSigns gaze_signs(const Eigen::Vector3d& pan_axis_optical, const Eigen::Vector3d& tilt_axis_optical);

// The pointing teacher of the rig's roles on its model (rig::load_model): joints, IK seed,
// start target (the rig's pointing cube's centre when the roles give none), shoulder,
// reach and projection radius (from the model's link lengths when not given), gaze
// joints and optical frame. Throws rig::ConfigError naming experiments.pointing.KEY for a
// joint the model lacks, or when the roles name no pointing arm.
PointingTeacherConfig pointing_teacher_config(const rig::RigConfig& rig, const model::RobotModel& model);

// The reach (m) of the chain from `shoulder_joint` to `hand_link`: the sum of the
// distances between consecutive joint origins along it, and the last to the hand, at q = 0.
double chain_reach(const model::RobotModel& model, const std::string& shoulder_joint, const std::string& hand_link);

}  // namespace eyehand::protocols
