// The parts of a robot the hand-eye and pointing experiments use, as a rig file's
// `experiments:` section names them (README.md, "Run the experiments on your robot"):
//
//   experiments:
//     arm:      {group: arm, joints: [J0, J1], home: {J: q}, stage1: {lower, upper, start}, stage2: {lower, upper}}
//     gaze:     {group: head, pan: J, tilt: J, vergence: J, start: [pan, tilt], optical_frame: LINK, mount: J}
//     hand_marker:   {link: LINK, xyz: [x, y, z], radius: R, color: red}
//     target_marker: {radius: R, color: blue}
//     pointing: {joints: [7 joints], home: [7 angles], start_target: [x, y, z], shoulder: J,
//                reach: R, projection_radius: R}
//
// Units SI and radians. Here the section is read and checked for types and ranges only;
// whether the names are joints and links of the rig's model, and whether the gaze chain
// can fixate, is checked against the rig by the experiments (tools/protocols/experiment_roles.h),
// and every such error names the key through fail().
#pragma once

#include "rig/params.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::rig {

// A marker's colour: which image channel dominates it (BGR index: 0 blue, 1 green, 2 red).
enum class MarkerColor { kBlue = 0, kGreen = 1, kRed = 2 };
const char* to_string(MarkerColor color);

struct JointRange {
  Eigen::Vector2d lower{0, 0}, upper{0, 0};  // rad, per experiment joint
};

struct ExperimentRoles {
  // The arm: its joint group and the two joints the first paper moves ("joint 0", the
  // shoulder, and "joint 1", the elbow); the others are held at the rig's home.
  std::string arm_group = "arm";
  std::vector<std::string> arm_joints;  // 2 names
  // Where the experiments hold the arm's other joints (joint name -> rad or m); joints not
  // named are at 0. Empty: eyehand's robot's home by name (model/home_posture.h). The
  // rig file's top-level home: replaces it again, joint by joint.
  std::vector<std::pair<std::string, double>> arm_home;
  std::optional<JointRange> stage1;     // stage 1's motion range (rad); none: from the joint limits
  std::optional<Eigen::Vector2d> stage1_start;  // where tracking starts (rad); none: mid-range
  std::optional<JointRange> stage2;     // stage 2's origins and reaching targets (rad); none: stage 1's

  // The gaze: a 2-DoF chain that turns the cameras (a pan-tilt unit, a neck's yaw and
  // pitch, or eyes' version and tilt); a vergence joint where the robot has one, held.
  std::string gaze_group = "head";
  std::string pan_joint, tilt_joint;
  std::string vergence_joint;                 // empty: none
  std::optional<Eigen::Vector2d> gaze_start;  // (pan, tilt) rad, before the hand is found; none: 0, 0
  double vergence_hold = 0.0;                 // rad, where the vergence joint is held
  // The cyclopean optical frame (a model link; z forward, x right, y down); empty: midway
  // between the stereo pair's optical frames.
  std::string optical_frame;
  // The fixed joint that stands the head (what `eyehand geometry` moves); empty: none.
  std::string head_mount;

  // The hand marker the head follows: a point on a model link, its sphere radius (none:
  // the link's sphere visual), and its colour.
  std::string marker_link;
  Eigen::Vector3d marker_offset = Eigen::Vector3d::Zero();  // m, in the link's frame
  std::optional<double> marker_radius;                      // m
  MarkerColor marker_color = MarkerColor::kRed;
  // The target (reaching) or ball (pointing): its sphere radius (none: no size check) and colour.
  std::optional<double> target_radius;  // m
  MarkerColor target_color = MarkerColor::kBlue;

  // The pointing experiment's arm: its joints (7), the IK's first seed, the point whose
  // solution every solve starts from (none: the pointing cube's centre), the shoulder
  // joint (its child frame's origin; empty: the second pointing joint's), and the reach
  // and the projection sphere's radius (none: from the model's link lengths).
  std::vector<std::string> pointing_joints;
  std::vector<double> pointing_home;  // rad, empty: all 0
  std::optional<Eigen::Vector3d> pointing_start_target;
  std::string shoulder_joint;
  std::optional<double> reach_m, projection_radius_m;

  // Where each part was read (an empty section for the built-in roles), for fail().
  Params arm_params, stage1_params, stage2_params, gaze_params, marker_params, target_params, pointing_params;
  bool from_file = false;

  // Throws ConfigError "FILE:LINE: experiments.SECTION.KEY: problem" for roles read from a
  // file, std::invalid_argument naming the key (and that the roles are eyehand's own
  // robot's) for the built-in ones. `section` is "arm", "arm.stage1", "gaze", ...
  [[noreturn]] void fail(const std::string& section, const std::string& key, const std::string& problem) const;
};

// Reads the `experiments:` section. Throws ConfigError naming file, line and key for a
// wrong type, a missing required key (arm.joints, gaze.pan, gaze.tilt,
// hand_marker.link), an unknown key, a range whose lower bound is not below its upper
// one, a start outside its range, an unknown colour or two markers of one colour.
ExperimentRoles parse_experiment_roles(const Params& experiments);

// The roles of eyehand's own robot (assets/urdf/eyehand_rig.urdf, assets/README.md):
// what a rig file without an `experiments:` section gets.
ExperimentRoles shipped_experiment_roles();

}  // namespace eyehand::rig
