#include "rig/experiment_roles.h"

#include <cmath>
#include <stdexcept>

namespace eyehand::rig {
namespace {

MarkerColor read_color(const Params& p, const std::string& key, MarkerColor fallback) {
  if (!p.has(key)) {
    p.accept(key);
    return fallback;
  }
  const std::string name = p.require<std::string>(key);
  if (name == "red") return MarkerColor::kRed;
  if (name == "green") return MarkerColor::kGreen;
  if (name == "blue") return MarkerColor::kBlue;
  p.fail(key, "unknown colour '" + name + "' (red, green or blue: the channel that dominates the marker's image)");
}

Eigen::Vector2d read_pair(const Params& p, const std::string& key) {
  const auto v = p.require<std::vector<double>>(key);
  if (v.size() != 2) p.fail(key, "expected 2 numbers (joint 0, joint 1 or pan, tilt; rad), got " + std::to_string(v.size()));
  return {v[0], v[1]};
}

std::optional<double> read_length(const Params& p, const std::string& key) {
  if (!p.has(key)) {
    p.accept(key);
    return std::nullopt;
  }
  const double v = p.require<double>(key);
  if (!(v > 0)) p.fail(key, "must be a positive length (m), got " + std::to_string(v));
  return v;
}

std::optional<JointRange> read_range(const Params& p) {
  if (!p.node().IsMap()) return std::nullopt;
  JointRange r{read_pair(p, "lower"), read_pair(p, "upper")};
  for (int i = 0; i < 2; ++i)
    if (!(r.lower[i] < r.upper[i]))
      p.fail("upper", "must exceed lower for joint " + std::to_string(i) + " (" + std::to_string(r.lower[i]) +
                          " and " + std::to_string(r.upper[i]) + " rad)");
  return r;
}

}  // namespace

const char* to_string(MarkerColor color) {
  switch (color) {
    case MarkerColor::kRed: return "red";
    case MarkerColor::kGreen: return "green";
    case MarkerColor::kBlue: return "blue";
  }
  return "?";
}

void ExperimentRoles::fail(const std::string& section, const std::string& key, const std::string& problem) const {
  const Params* p = section == "arm"          ? &arm_params
                    : section == "arm.stage1" ? &stage1_params
                    : section == "arm.stage2" ? &stage2_params
                    : section == "gaze"       ? &gaze_params
                    : section == "hand_marker" ? &marker_params
                    : section == "target_marker" ? &target_params
                    : section == "pointing"   ? &pointing_params
                                              : nullptr;
  if (from_file && p && !p->file().empty()) p->fail(key, problem);
  throw std::invalid_argument("experiments." + section + (key.empty() ? "" : "." + key) + ": " + problem +
                              " (the built-in roles of eyehand's own robot: a rig file names its robot's own in "
                              "its experiments: section)");
}

ExperimentRoles parse_experiment_roles(const Params& experiments) {
  ExperimentRoles r;
  r.from_file = true;
  if (!experiments.node().IsMap()) experiments.fail("", "expected a map with arm, gaze and hand_marker");

  if (!experiments.has("arm")) experiments.fail("arm", "missing (the arm group and its two experiment joints)");
  r.arm_params = experiments.section("arm");
  const Params& arm = r.arm_params;
  r.arm_group = arm.get<std::string>("group", r.arm_group);
  r.arm_joints = arm.require<std::vector<std::string>>("joints");
  if (r.arm_joints.size() != 2 || r.arm_joints[0] == r.arm_joints[1])
    arm.fail("joints", "expected two different joints (joint 0, the shoulder, and joint 1, the elbow)");
  if (arm.has("home")) {
    const Params home = arm.section("home");
    for (const std::string& joint : home.keys("joint")) r.arm_home.emplace_back(joint, home.require<double>(joint));
    home.finish();
  }
  r.stage1_params = arm.section("stage1");
  r.stage1 = read_range(r.stage1_params);
  if (r.stage1_params.has("start")) {
    if (!r.stage1) r.stage1_params.fail("start", "needs lower and upper beside it");
    r.stage1_start = read_pair(r.stage1_params, "start");
    if ((r.stage1_start->array() < r.stage1->lower.array()).any() || (r.stage1_start->array() > r.stage1->upper.array()).any())
      r.stage1_params.fail("start", "is outside [lower, upper]");
  }
  r.stage1_params.finish();
  r.stage2_params = arm.section("stage2");
  r.stage2 = read_range(r.stage2_params);
  r.stage2_params.finish();
  arm.finish();

  if (!experiments.has("gaze")) experiments.fail("gaze", "missing (the joints that turn the cameras: pan and tilt)");
  r.gaze_params = experiments.section("gaze");
  const Params& gaze = r.gaze_params;
  r.gaze_group = gaze.get<std::string>("group", r.gaze_group);
  r.pan_joint = gaze.require<std::string>("pan");
  r.tilt_joint = gaze.require<std::string>("tilt");
  if (r.pan_joint == r.tilt_joint) gaze.fail("tilt", "is the pan joint too; the gaze needs two joints");
  r.vergence_joint = gaze.get<std::string>("vergence", "");
  if (r.vergence_joint == r.pan_joint || r.vergence_joint == r.tilt_joint)
    gaze.fail("vergence", "is the pan or the tilt joint");
  r.vergence_hold = gaze.get<double>("vergence_hold", 0.0);
  if (gaze.has("vergence_hold") && r.vergence_joint.empty()) gaze.fail("vergence_hold", "needs a vergence joint");
  if (gaze.has("start")) r.gaze_start = read_pair(gaze, "start");
  r.optical_frame = gaze.get<std::string>("optical_frame", "");
  r.head_mount = gaze.get<std::string>("mount", "");
  gaze.finish();

  if (!experiments.has("hand_marker")) experiments.fail("hand_marker", "missing (the marker on the hand the head follows)");
  r.marker_params = experiments.section("hand_marker");
  const Params& marker = r.marker_params;
  r.marker_link = marker.require<std::string>("link");
  r.marker_offset = marker.get_vector3("xyz", r.marker_offset);
  r.marker_radius = read_length(marker, "radius");
  r.marker_color = read_color(marker, "color", r.marker_color);
  marker.finish();

  r.target_params = experiments.section("target_marker");
  const Params& target = r.target_params;
  r.target_radius = read_length(target, "radius");
  r.target_color = read_color(target, "color", r.target_color);
  target.finish();
  if (r.target_color == r.marker_color)
    (target.has("color") ? target : marker).fail("color", std::string("the hand and the target marker are both ") +
                                                              to_string(r.marker_color) + ": the detector tells them apart by colour");

  r.pointing_params = experiments.section("pointing");
  const Params& pointing = r.pointing_params;
  r.pointing_joints = pointing.get<std::vector<std::string>>("joints", {});
  if (pointing.node().IsMap() && r.pointing_joints.size() != 7)
    pointing.fail("joints", "expected the 7 arm joints the pointing teacher moves, got " +
                                std::to_string(r.pointing_joints.size()));
  r.pointing_home = pointing.get<std::vector<double>>("home", {});
  if (!r.pointing_home.empty() && r.pointing_home.size() != r.pointing_joints.size())
    pointing.fail("home", "has " + std::to_string(r.pointing_home.size()) + " angles for " +
                              std::to_string(r.pointing_joints.size()) + " joints");
  if (pointing.has("start_target")) r.pointing_start_target = pointing.require_vector3("start_target");
  r.shoulder_joint = pointing.get<std::string>("shoulder", "");
  r.reach_m = read_length(pointing, "reach");
  r.projection_radius_m = read_length(pointing, "projection_radius");
  pointing.finish();
  experiments.finish();
  return r;
}

ExperimentRoles shipped_experiment_roles() {
  ExperimentRoles r;
  r.arm_joints = {"arm_joint_2", "arm_joint_4"};
  // The first paper's ranges on our arm (assets/README.md, "Experiment joints").
  r.stage1 = JointRange{{-40.0 * M_PI / 180.0, 45.0 * M_PI / 180.0}, {30.0 * M_PI / 180.0, 95.0 * M_PI / 180.0}};
  r.stage1_start = Eigen::Vector2d(-5.0 * M_PI / 180.0, 70.0 * M_PI / 180.0);
  r.stage2 = r.stage1;
  r.pan_joint = "head_pan_joint";
  r.tilt_joint = "head_tilt_joint";
  // The hand at the range's middle is ~20 deg below the horizon.
  r.gaze_start = Eigen::Vector2d(0.0, -20.0 * M_PI / 180.0);
  r.optical_frame = "camera_optical_frame";
  r.head_mount = "head_post_joint";
  r.marker_link = "hand_led";
  r.marker_radius = 0.012;  // the URDF's sphere, also on rigs that name no model (a mock)
  r.target_radius = 0.006;  // assets/rigs/sim.yaml's target LED
  r.pointing_joints = {"arm_joint_1", "arm_joint_2", "arm_joint_3", "arm_joint_4",
                       "arm_joint_5", "arm_joint_6", "arm_joint_7"};
  r.pointing_home = {0.0, -0.0872664626, 1.5707963268, 1.2217304764, 1.5707963268, -0.5235987756, 0.0};
  r.pointing_start_target = Eigen::Vector3d(1.40, -0.75, 1.35);
  r.shoulder_joint = "arm_joint_2";
  r.reach_m = 0.98;
  r.projection_radius_m = 0.95;
  return r;
}

}  // namespace eyehand::rig
