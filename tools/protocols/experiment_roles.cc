#include "tools/protocols/experiment_roles.h"

#include "model/home_posture.h"
#include "model/kinematics.h"
#include "tools/protocols/pointing_data.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace eyehand::protocols {
namespace {

using rig::ExperimentRoles;

// Whether moving `joint` moves `link`: the joint is on the path from the link to the root.
bool moves(const model::RobotModel& m, int joint, int link) {
  for (int l = link; l >= 0;) {
    const int j = m.links[l].parent_joint;
    if (j < 0) return false;
    if (j == joint) return true;
    l = m.joints[j].parent_link;
  }
  return false;
}

void check_group_joint(rig::Rig& rig, const ExperimentRoles& r, const std::string& section, const std::string& key,
                       const std::string& group, const std::string& joint) {
  const auto& spec = rig.joint_group(group).spec().joints;
  if (std::none_of(spec.begin(), spec.end(), [&](const rig::JointSpec& s) { return s.name == joint; })) {
    std::string names;
    for (const auto& s : spec) names += (names.empty() ? "" : ", ") + s.name;
    r.fail(section, key, "'" + joint + "' is not a joint of the group '" + group + "' (" + names + ")");
  }
}

void check_model_joint(const model::RobotModel& m, const ExperimentRoles& r, const std::string& section,
                       const std::string& key, const std::string& joint, bool movable) {
  if (!m.has_joint(joint)) r.fail(section, key, "'" + joint + "' is not a joint of " + m.source_file.string());
  if (movable && !m.joint(joint).movable()) r.fail(section, key, "'" + joint + "' is a fixed joint");
  if (!movable && m.joint(joint).movable()) r.fail(section, key, "'" + joint + "' moves; it must be a fixed joint");
}

// The first sphere among the link's visuals: its radius (m), or 0.
double sphere_radius(const model::Link& link) {
  for (const model::Visual& v : link.visuals)
    if (v.geometry.kind == model::Geometry::Kind::kSphere) return v.geometry.radius;
  return 0.0;
}

// The model's joint vector with the arm group at `home` (names in `arm`), the rest 0.
Eigen::VectorXd rest_q(const model::Kinematics& k, const std::vector<std::string>& arm, const std::vector<double>& home) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(k.dof());
  for (std::size_t i = 0; i < arm.size() && i < home.size(); ++i)
    if (k.model().has_joint(arm[i])) {
      const int index = k.q_index(k.model().joint_index(arm[i]));
      if (index >= 0) q[index] = home[i];
    }
  return q;
}

// The link the rig's stereo pair is fixed to and the cyclopean optical frame in it, from
// the roles' optical frame or the stereo component's URDF frames; false when the pair is
// mounted by the rig file (then only ground truth knows it).
bool optical_frame_in_model(rig::Rig& rig, const model::RobotModel& m, const ExperimentRoles& r, int& link,
                            Eigen::Isometry3d& link_T_optical) {
  link_T_optical = Eigen::Isometry3d::Identity();
  if (!r.optical_frame.empty()) {
    if (!m.has_link(r.optical_frame)) r.fail("gaze", "optical_frame", "'" + r.optical_frame + "' is not a link of " + m.source_file.string());
    link = m.link_index(r.optical_frame);
    return true;
  }
  const rig::ComponentConfig* stereo = nullptr;
  for (const auto& c : rig.config().components)
    if (c.kind == rig::ComponentKind::kStereoCamera) stereo = &c;
  if (!stereo) return false;
  const YAML::Node& node = stereo->params.node();
  if (node["mount"]) return false;
  // The frames the rig file names, else those the rig reports.
  rig::GroundTruth* truth = rig.ground_truth();
  std::string left = node["left_frame"] ? node["left_frame"].as<std::string>() : std::string();
  std::string right = node["right_frame"] ? node["right_frame"].as<std::string>() : std::string();
  if (left.empty() && truth) left = truth->left_camera_frame();
  if (right.empty() && truth) right = truth->right_camera_frame();
  if (!m.has_link(left) || !m.has_link(right)) return false;
  // Midway between the two frames, in the left one's orientation: on a parallel pair the
  // cyclopean frame.
  const model::Kinematics k(std::make_shared<const model::RobotModel>(m));
  const auto poses = k.link_poses(Eigen::VectorXd::Zero(k.dof()));
  const Eigen::Isometry3d& l = poses[m.link_index(left)];
  link = m.link_index(left);
  link_T_optical.translation() = l.inverse() * (0.5 * (poses[m.link_index(right)].translation() + l.translation()));
  return true;
}

}  // namespace

vision::FixationSigns gaze_signs(const Eigen::Vector3d& pan, const Eigen::Vector3d& tilt) {
  auto text = [](const Eigen::Vector3d& v) {
    return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) + ")";
  };
  // A positive turn about axis a moves the line of sight (z) by a x z = (a_y, -a_x, 0) in
  // the image (x right, y down): pan must move it sideways, tilt up and down.
  constexpr double kMinTurn = 0.5;  // of the axis' length: the axis is not within 30 deg of the line of sight
  const double pan_turn = std::hypot(pan.x(), pan.y()), tilt_turn = std::hypot(tilt.x(), tilt.y());
  if (!(pan.norm() > 0) || pan_turn < kMinTurn * pan.norm())
    throw std::invalid_argument("the pan axis " + text(pan) + " (optical frame) is along the line of sight: it rolls the view");
  if (!(tilt.norm() > 0) || tilt_turn < kMinTurn * tilt.norm())
    throw std::invalid_argument("the tilt axis " + text(tilt) + " (optical frame) is along the line of sight: it rolls the view");
  if (pan.normalized().cross(tilt.normalized()).norm() < 0.2)
    throw std::invalid_argument("the pan and tilt axes " + text(pan) + " and " + text(tilt) +
                                " (optical frame) are parallel: they turn the line of sight the same way");
  if (std::abs(pan.y()) <= std::abs(pan.x()))
    throw std::invalid_argument("the pan axis " + text(pan) + " (optical frame) turns the line of sight up and down, "
                                "not sideways: are pan and tilt swapped?");
  if (std::abs(tilt.x()) <= std::abs(tilt.y()))
    throw std::invalid_argument("the tilt axis " + text(tilt) + " (optical frame) turns the line of sight sideways, "
                                "not up and down: are pan and tilt swapped?");
  // The paper's d_pan > 0 turns left (-x), d_tilt > 0 up (-y).
  return {pan.y() < 0 ? 1.0 : -1.0, tilt.x() > 0 ? 1.0 : -1.0};
}

RigRoles resolve_roles(rig::Rig& rig) {
  RigRoles out;
  out.named = rig.config().experiment_roles();
  const ExperimentRoles& r = out.named;
  out.joints.joint0 = r.arm_joints.at(0);
  out.joints.joint1 = r.arm_joints.at(1);
  out.joints.pan_joint = r.pan_joint;
  out.joints.tilt_joint = r.tilt_joint;
  out.joints.arm_group = r.arm_group;
  out.joints.gaze_group = r.gaze_group;
  out.joints.vergence_joint = r.vergence_joint;
  out.joints.vergence_hold = r.vergence_hold;
  // A rig without roles of its own lists everything it lacks for eyehand's (the message
  // a foreign robot without an experiments: section gets).
  if (!r.from_file) require_hand_eye_rig(rig, out.joints, r.marker_link);
  if (!rig.has_joint_group(r.arm_group)) r.fail("arm", "group", "the rig has no joint group '" + r.arm_group + "'");
  if (!rig.has_joint_group(r.gaze_group)) r.fail("gaze", "group", "the rig has no joint group '" + r.gaze_group + "'");
  check_group_joint(rig, r, "arm", "joints", r.arm_group, r.arm_joints[0]);
  check_group_joint(rig, r, "arm", "joints", r.arm_group, r.arm_joints[1]);
  check_group_joint(rig, r, "gaze", "pan", r.gaze_group, r.pan_joint);
  check_group_joint(rig, r, "gaze", "tilt", r.gaze_group, r.tilt_joint);
  if (!r.vergence_joint.empty()) check_group_joint(rig, r, "gaze", "vergence", r.gaze_group, r.vergence_joint);
  if (!rig.has_stereo()) r.fail("gaze", "", "the rig has no stereo camera");

  const rig::JointGroupSpec& arm = rig.joint_group(r.arm_group).spec();
  for (const auto& j : arm.joints) out.arm_group_joints.push_back(j.name);
  for (const auto& name : out.arm_group_joints) out.joints.home.push_back(r.arm_home.empty() ? model::home_position(name) : 0.0);
  for (const auto& [joint, q] : r.arm_home)
    if (std::find(out.arm_group_joints.begin(), out.arm_group_joints.end(), joint) == out.arm_group_joints.end())
      r.fail("arm", "home", "'" + joint + "' is not a joint of the group '" + r.arm_group + "'");
  apply_rig_home(out.joints.home, out.arm_group_joints, r.arm_home);
  apply_rig_home(out.joints.home, out.arm_group_joints, rig.config().home);

  // Ranges: the roles', else the middle half of each joint's limits.
  const rig::JointSpec& j0 = arm.joints[arm.index(r.arm_joints[0])];
  const rig::JointSpec& j1 = arm.joints[arm.index(r.arm_joints[1])];
  if (r.stage1) {
    out.stage1 = *r.stage1;
  } else {
    const Eigen::Vector2d lo(j0.lower, j1.lower), hi(j0.upper, j1.upper);
    if (!lo.allFinite() || !hi.allFinite())
      r.fail("arm", "stage1", "not given, and a continuous experiment joint has no limits to take it from");
    out.stage1 = {lo + 0.25 * (hi - lo), hi - 0.25 * (hi - lo)};
  }
  for (int i = 0; i < 2; ++i) {
    const rig::JointSpec& j = i == 0 ? j0 : j1;
    if (out.stage1.lower[i] < j.lower || out.stage1.upper[i] > j.upper)
      r.fail("arm.stage1", "lower", "joint '" + j.name + "' reaches only [" + std::to_string(j.lower) + ", " +
                                        std::to_string(j.upper) + "] rad");
  }
  out.stage1_start = r.stage1_start ? *r.stage1_start : Eigen::Vector2d(0.5 * (out.stage1.lower + out.stage1.upper));
  out.stage2 = r.stage2 ? *r.stage2 : out.stage1;
  out.gaze_start = r.gaze_start ? *r.gaze_start : Eigen::Vector2d::Zero();
  out.target_radius_m = r.target_radius.value_or(0.0);

  const bool has_model = !rig.config().model.empty();
  if (!has_model) {
    out.marker_radius_m = r.marker_radius.value_or(0.0);
    return out;
  }
  const model::RobotModel& m = *rig.model();
  check_model_joint(m, r, "arm", "joints", r.arm_joints[0], true);
  check_model_joint(m, r, "arm", "joints", r.arm_joints[1], true);
  check_model_joint(m, r, "gaze", "pan", r.pan_joint, true);
  check_model_joint(m, r, "gaze", "tilt", r.tilt_joint, true);
  if (!r.vergence_joint.empty()) check_model_joint(m, r, "gaze", "vergence", r.vergence_joint, true);
  if (!r.head_mount.empty()) check_model_joint(m, r, "gaze", "mount", r.head_mount, false);
  if (!m.has_link(r.marker_link))
    r.fail("hand_marker", "link", "'" + r.marker_link + "' is not a link of " + m.source_file.string());
  const int marker = m.link_index(r.marker_link);
  const int arm0 = m.joint_index(r.arm_joints[0]), arm1 = m.joint_index(r.arm_joints[1]);
  if (!moves(m, arm0, marker) || !moves(m, arm1, marker))
    r.fail("hand_marker", "link", "'" + r.marker_link + "' is not moved by both experiment joints (" + r.arm_joints[0] +
                                      ", " + r.arm_joints[1] + ")");
  out.marker_radius_m = r.marker_radius ? *r.marker_radius : sphere_radius(m.links[marker]);
  if (!(out.marker_radius_m > 0))
    r.fail("hand_marker", "radius", "not given, and the link '" + r.marker_link + "' has no sphere to take it from");

  // The gaze chain's axes at rest (the arm at home, the gaze at 0) in the optical frame.
  const int pan = m.joint_index(r.pan_joint), tilt = m.joint_index(r.tilt_joint);
  int camera_link = -1;
  Eigen::Isometry3d link_T_optical;
  Eigen::Isometry3d world_T_optical;
  const auto shared = rig.model();
  const model::Kinematics k(shared);
  const auto poses = k.link_poses(rest_q(k, out.arm_group_joints, out.joints.home));
  if (optical_frame_in_model(rig, m, r, camera_link, link_T_optical)) {
    world_T_optical = poses[camera_link] * link_T_optical;
  } else {
    // A pair the rig file mounts on a link: where that link is decides what moves it.
    const rig::ComponentConfig* stereo = nullptr;
    for (const auto& c : rig.config().components)
      if (c.kind == rig::ComponentKind::kStereoCamera) stereo = &c;
    const YAML::Node mount = stereo ? stereo->params.node()["mount"] : YAML::Node();
    const std::string on = mount && mount.IsMap() && mount["link"] ? mount["link"].as<std::string>() : "world";
    if (on == "world" || !m.has_link(on))
      r.fail("gaze", "", "the stereo pair is mounted on " + on + ", which the gaze joints '" + r.pan_joint + "' and '" +
                             r.tilt_joint + "' do not move");
    camera_link = m.link_index(on);
    rig::GroundTruth* truth = rig.ground_truth();
    Eigen::Isometry3d left, right;
    if (!truth || !truth->link_pose(truth->left_camera_frame(), left) || !truth->link_pose(truth->right_camera_frame(), right))
      r.fail("gaze", "optical_frame", "not given, and the stereo pair is not in the model: name the cyclopean optical frame");
    // Ground truth is of the rig's current posture: the axes are taken there too.
    world_T_optical = left;
    world_T_optical.translation() = 0.5 * (left.translation() + right.translation());
  }
  for (const auto& [joint, key] : {std::pair{pan, "pan"}, std::pair{tilt, "tilt"}})
    if (!moves(m, joint, camera_link))
      r.fail("gaze", key, "'" + m.joints[joint].name + "' does not move the cameras (" + m.links[camera_link].name + ")");
  auto axis_in_optical = [&](int joint) -> Eigen::Vector3d {
    const model::Joint& j = m.joints[joint];
    return world_T_optical.linear().transpose() * (poses[j.child_link].linear() * j.axis);
  };
  try {
    out.signs = gaze_signs(axis_in_optical(pan), axis_in_optical(tilt));
  } catch (const std::invalid_argument& e) {
    r.fail("gaze", "", std::string("cannot fixate: ") + e.what());
  }
  return out;
}

double chain_reach(const model::RobotModel& m, const std::string& shoulder_joint, const std::string& hand_link) {
  const model::Kinematics k(std::make_shared<const model::RobotModel>(m));
  const auto poses = k.link_poses(Eigen::VectorXd::Zero(k.dof()));
  const int shoulder = m.joint_index(shoulder_joint);
  const int hand = m.link_index(hand_link);
  // From the hand up to the shoulder joint's child, summing the hops between movable
  // joints' frames (fixed joints between them add no reach of their own but their offsets).
  double reach = 0.0;
  Eigen::Vector3d last = poses[hand].translation();
  for (int l = hand; l >= 0;) {
    const int j = m.links[l].parent_joint;
    if (j < 0) break;
    if (m.joints[j].movable() || j == shoulder) {
      const Eigen::Vector3d p = poses[m.joints[j].child_link].translation();
      reach += (p - last).norm();
      last = p;
    }
    if (j == shoulder) return reach;
    l = m.joints[j].parent_link;
  }
  throw std::invalid_argument("chain_reach: '" + hand_link + "' is not moved by '" + shoulder_joint + "'");
}

PointingTeacherConfig pointing_teacher_config(const rig::RigConfig& rig, const model::RobotModel& m) {
  const ExperimentRoles r = rig.experiment_roles();
  if (r.pointing_joints.empty())
    r.fail("pointing", "joints", "missing: the pointing experiment needs the 7 arm joints its teacher moves");
  PointingTeacherConfig c;
  c.arm_joints = r.pointing_joints;
  for (const auto& j : c.arm_joints) check_model_joint(m, r, "pointing", "joints", j, true);
  c.home_posture = r.pointing_home.empty() ? std::vector<double>(c.arm_joints.size(), 0.0) : r.pointing_home;
  c.start_target = r.pointing_start_target ? *r.pointing_start_target : rig_ball_cube(rig).centre();
  if (!m.has_link(r.marker_link))
    r.fail("hand_marker", "link", "'" + r.marker_link + "' is not a link of " + m.source_file.string());
  c.hand_link = r.marker_link;
  c.hand_offset = r.marker_offset;
  c.shoulder_joint = r.shoulder_joint.empty() ? c.arm_joints[1] : r.shoulder_joint;
  check_model_joint(m, r, "pointing", "shoulder", c.shoulder_joint, true);
  c.reach_m = r.reach_m ? *r.reach_m : chain_reach(m, c.shoulder_joint, c.hand_link);
  // A little inside the reach, where the arm is not singular.
  c.reach_radius_m = r.projection_radius_m ? *r.projection_radius_m : c.reach_m - 0.03;
  if (!(c.reach_radius_m > 0) || c.reach_radius_m > c.reach_m)
    r.fail("pointing", "projection_radius", "must be in (0, reach = " + std::to_string(c.reach_m) + " m]");
  check_model_joint(m, r, "gaze", "pan", r.pan_joint, true);
  check_model_joint(m, r, "gaze", "tilt", r.tilt_joint, true);
  c.pan_joint = r.pan_joint;
  c.tilt_joint = r.tilt_joint;
  c.camera_frame = r.optical_frame;
  for (const auto& [joint, q] : rig.home)
    if (m.has_joint(joint) && m.joint(joint).movable()) c.held.emplace_back(joint, q);
  if (c.camera_frame.empty())
    r.fail("gaze", "optical_frame", "missing: the pointing teacher needs the cyclopean optical frame as a link of the model");
  if (!m.has_link(c.camera_frame))
    r.fail("gaze", "optical_frame", "'" + c.camera_frame + "' is not a link of " + m.source_file.string());
  return c;
}

}  // namespace eyehand::protocols
