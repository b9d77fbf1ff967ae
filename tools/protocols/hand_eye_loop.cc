#include "tools/protocols/hand_eye_loop.h"

#include "model/robot_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eyehand::protocols {

HandEyeConfig with_roles(HandEyeConfig base, const RigRoles& roles) {
  const std::vector<double> home = base.joints.home;
  const double opening = base.joints.gripper_opening;
  base.joints = roles.joints;
  if (!home.empty()) base.joints.home = home;
  base.joints.gripper_opening = opening;
  base.detector.red.channel = static_cast<int>(roles.named.marker_color);
  base.detector.blue.channel = static_cast<int>(roles.named.target_color);
  base.red_size.radius_m = roles.marker_radius_m;
  base.blue_size.radius_m = roles.target_radius_m;
  base.fixation.pan_sign = roles.signs.pan_sign;
  base.fixation.tilt_sign = roles.signs.tilt_sign;
  return base;
}

void ExperimentJoints::validate() const {
  // Unnamed joints are the rig's roles', checked against the rig (resolve_roles).
  if (named() && (joint1.empty() || joint0 == joint1))
    throw std::invalid_argument("experiment joints: joint0 and joint1 must be two different arm joints");
  if (named() && (pan_joint.empty() || tilt_joint.empty() || pan_joint == tilt_joint))
    throw std::invalid_argument("experiment joints: pan_joint and tilt_joint must be two different joints");
  if (!std::isfinite(gripper_opening) || gripper_opening < 0)
    throw std::invalid_argument("experiment joints: gripper_opening must be a non-negative length (m)");
  for (double q : home)
    if (!std::isfinite(q)) throw std::invalid_argument("experiment joints: home has a non-finite angle");
}

void HandEyeConfig::validate() const {
  joints.validate();
  detector.validate();
  red_size.validate();
  blue_size.validate();
  fixation.validate();
  if (max_failed_ticks < 1) throw std::invalid_argument("max_failed_ticks: " + std::to_string(max_failed_ticks) + " must be >= 1");
}

void require_hand_eye_rig(rig::Rig& rig, const ExperimentJoints& joints, const std::string& marker_link) {
  std::vector<std::string> missing;
  const auto names = rig.joint_group_names();
  auto group_with = [&](const std::string& group, const std::vector<std::string>& wanted, const std::string& what) {
    std::string joint_list;
    for (const auto& j : wanted) joint_list += (joint_list.empty() ? "" : ", ") + j;
    if (std::find(names.begin(), names.end(), group) == names.end()) {
      missing.push_back("a joint group '" + group + "' with " + what + " (" + joint_list + ")");
      return;
    }
    for (const auto& j : wanted) {
      const auto& spec = rig.joint_group(group).spec().joints;
      if (std::none_of(spec.begin(), spec.end(), [&](const rig::JointSpec& s) { return s.name == j; })) {
        missing.push_back("joint '" + j + "' in the group '" + group + "' (" + what + ")");
      }
    }
  };
  group_with(joints.arm_group, {joints.joint0, joints.joint1}, "the two experiment joints");
  group_with(joints.gaze_group, {joints.pan_joint, joints.tilt_joint}, "a pan and a tilt joint");
  if (!rig.has_stereo()) missing.push_back("a stereo camera");
  if (!rig.config().model.empty() && !rig.model()->has_link(marker_link)) {
    missing.push_back("a hand marker (the link '" + marker_link + "', which the simulator draws as the red LED)");
  }
  if (missing.empty()) return;
  std::string groups;
  for (const auto& g : names) groups += (groups.empty() ? "" : ", ") + g + " (" + std::to_string(rig.joint_group(g).spec().size()) + " joints)";
  std::string text = "rig '" + rig.config().name + "' cannot run the hand-eye experiments; they need ";
  for (std::size_t i = 0; i < missing.size(); ++i) text += (i ? "; " : "") + missing[i];
  std::string monos;
  for (const auto& c : rig.camera_names()) monos += (monos.empty() ? "" : ", ") + c;
  text += ". The rig has joint groups " + (groups.empty() ? std::string("none") : groups) +
          (rig.has_stereo() ? " and a stereo camera" : " and no stereo camera") +
          (monos.empty() ? "" : " (mono cameras: " + monos + ")") +
          "; a rig file names its robot's own in its experiments: section (README.md, \"Run the experiments on "
          "your robot\"); eyehand view and eyehand dump work on any simulated rig";
  throw std::runtime_error(text);
}

void apply_rig_home(std::vector<double>& home, const std::vector<std::string>& joints,
                    const std::vector<std::pair<std::string, double>>& rig_home) {
  for (const auto& [name, q] : rig_home)
    for (std::size_t i = 0; i < joints.size() && i < home.size(); ++i)
      if (joints[i] == name) home[i] = q;
}

HandEyeLoop::HandEyeLoop(rig::Rig& rig, const HandEyeConfig& config)
    : rig_(rig),
      roles_(resolve_roles(rig)),
      config_(config.joints.named() ? config : with_roles(config, roles_)),
      tracker_(config_.detector),
      fixation_(config_.fixation) {
  config_.validate();
  require_hand_eye_rig(rig_, config_.joints, roles_.named.marker_link);
  const rig::JointGroupSpec& arm = arm_group().spec();
  const rig::JointGroupSpec& head = gaze_group().spec();
  joint0_ = arm.index(config_.joints.joint0);
  joint1_ = arm.index(config_.joints.joint1);
  pan_ = head.index(config_.joints.pan_joint);
  tilt_ = head.index(config_.joints.tilt_joint);
  if (!config_.joints.vergence_joint.empty()) vergence_ = head.index(config_.joints.vergence_joint);
  if (!config_.joints.home.empty() && config_.joints.home.size() != arm.size())
    throw std::invalid_argument("experiment joints: home has " + std::to_string(config_.joints.home.size()) +
                                " angles, the arm has " + std::to_string(arm.size()) + " joints");
  arm_command_ = config_.joints.home.empty() ? std::vector<double>(arm.size(), 0.0) : config_.joints.home;
  // The rig file's home (RigConfig::home) replaces it joint by joint: a rig held
  // differently is described once, in its file.
  std::vector<std::string> arm_names;
  for (const auto& j : arm.joints) arm_names.push_back(j.name);
  apply_rig_home(arm_command_, arm_names, rig_.config().home);
  config_.joints.home = arm_command_;
  arm_lower_ = {arm.joints[joint0_].lower, arm.joints[joint1_].lower};
  arm_upper_ = {arm.joints[joint0_].upper, arm.joints[joint1_].upper};

  const rig::StereoSpec& spec = rig_.stereo().spec();
  geometry_ = spec;  // the rig's spec is vision's geometry (model/core/pinhole.h), validated by the camera

  // Start from where the joints are: nothing jumps.
  const auto& arm_now = arm_group().last_command();
  const auto& head_now = gaze_group().last_command();
  if (arm_now.size() == arm.size()) arm_target_ = {arm_now[joint0_], arm_now[joint1_]};
  if (head_now.size() == head.size()) head_target_ = {head_now[pan_], head_now[tilt_]};
}

void HandEyeLoop::command_arm(const Eigen::Vector2d& q) { arm_target_ = q; }

void HandEyeLoop::command_head(const Eigen::Vector2d& pan_tilt) { head_target_ = pan_tilt; }

void HandEyeLoop::count_failure(const rig::Status& s) {
  // An emergency stop ends the run at once: no tick more.
  if (s.code() == rig::StatusCode::kEmergencyStop) throw std::runtime_error("rig '" + rig_.config().name + "': " + s.message());
  if (++failed_in_a_row_ < config_.max_failed_ticks) return;
  throw std::runtime_error("rig '" + rig_.config().name + "' failed " + std::to_string(failed_in_a_row_) +
                           " ticks in a row; the last: " + s.message());
}

TickView HandEyeLoop::tick() {
  TickView view = measure_tick();
  if (observer_) observer_->on_tick(rig_, observation_, view);
  return view;
}

TickView HandEyeLoop::measure_tick() {
  TickView view;
  arm_command_[joint0_] = arm_target_[0];
  arm_command_[joint1_] = arm_target_[1];
  std::vector<double> head_command = gaze_group().last_command();
  head_command[pan_] = head_target_[0];
  head_command[tilt_] = head_target_[1];
  // A vergence joint stays where the roles hold it: the pair stays as parallel as the
  // triangulation assumes.
  if (vergence_) head_command[*vergence_] = config_.joints.vergence_hold;
  if (rig::Status s = arm_group().write(rig::JointCommand::position(arm_command_)); !s) view.status = s;
  if (rig::Status s = gaze_group().write(rig::JointCommand::position(head_command)); !s) view.status = s;
  if (rig_.has_joint_group("gripper")) {
    const std::vector<double> opening(rig_.gripper().spec().size(), config_.joints.gripper_opening);
    if (rig::Status s = rig_.gripper().write(rig::JointCommand::position(opening)); !s) view.status = s;
  }
  if (rig::Status s = rig_.step(); !s) {
    view.status = s;
    count_failure(s);
    return view;
  }
  ++ticks_;
  if (use_regions()) rig_.stereo().request_regions(next_left_, next_right_);
  rig::Status observed = rig_.observe(observation_);
  if (!observed && view.status) view.status = observed;
  if (observed) failed_in_a_row_ = 0; else count_failure(observed);
  const auto& arm_state = observation_.joint_state(config_.joints.arm_group);
  const auto& head_state = observation_.joint_state(config_.joints.gaze_group);
  view.stamp_s = observation_.frame.stamp.seconds();
  if (arm_state.position.size() > std::max(joint0_, joint1_))
    view.arm = {arm_state.position[joint0_], arm_state.position[joint1_]};
  if (head_state.position.size() > std::max(pan_, tilt_))
    view.head = {head_state.position[pan_], head_state.position[tilt_]};
  if (!observation_.has_frame) return view;

  detect(view);
  if (view.red.seen_by_both()) {
    view.red_point = vision::triangulate(geometry_, view.red.left.pixel, view.red.right.pixel);
    if (vision::flag_not_a_marker(geometry_, config_.red_size, view.red, view.red_point)) ++implausible_;
    vision::flag_partly_hidden(geometry_, config_.red_size, view.red, view.red_point);
  }
  if (view.red.seen_by_both()) ++hand_seen_ticks_;
  if (view.blue.seen_by_both()) {
    view.blue_point = vision::triangulate(geometry_, view.blue.left.pixel, view.blue.right.pixel);
    if (vision::flag_not_a_marker(geometry_, config_.blue_size, view.blue, view.blue_point)) ++implausible_;
    vision::flag_partly_hidden(geometry_, config_.blue_size, view.blue, view.blue_point);
  }

  if (follow_) {
    const vision::StereoPoint& target = *follow_ == vision::Led::kRed ? view.red_point : view.blue_point;
    view.fixation = fixation_.correction(target);
    if (view.fixation.fixated) ++fixated_ticks_;
    if (view.fixation.valid) {
      const Eigen::Vector2d raw = vision::FixationController::line_of_sight_correction(target.position_m);
      view.fixating_posture = {view.head[0] + config_.fixation.pan_sign * raw[0],
                               view.head[1] + config_.fixation.tilt_sign * raw[1],
                               vision::vergence_from_depth(target.position_m.norm(), geometry_.baseline_m)};
      // From the measured posture, as the paper's PTU update: a lagging head is not
      // pushed further by corrections it has not carried out yet.
      head_target_ = view.head + Eigen::Vector2d(view.fixation.d_pan_rad, view.fixation.d_tilt_rad);
    }
  }
  return view;
}

void HandEyeLoop::search_target(bool on) {
  search_target_ = on;
  if (on) return;
  tracker_.forget(vision::Eye::kLeft, vision::Led::kBlue);
  tracker_.forget(vision::Eye::kRight, vision::Led::kBlue);
}

bool HandEyeLoop::use_regions() const {
  return config_.regions_of_interest && rig_.has_stereo() && rig_.stereo().supports_regions() && !rig_.recording();
}

void HandEyeLoop::detect(TickView& view) {
  rig::StereoFrame& frame = observation_.frame;
  const vision::LedTracker before = tracker_;
  auto search = [&] {
    view.red = tracker_.update(frame.left, frame.right, vision::Led::kRed);
    if (search_target_) view.blue = tracker_.update(frame.left, frame.right, vision::Led::kBlue);
  };
  search();
  auto within = [](const vision::LedObservation& o, const cv::Rect& valid) { return (o.pixels_read & valid) == o.pixels_read; };
  bool enough = within(view.red.left, frame.left_valid) && within(view.red.right, frame.right_valid);
  if (search_target_) enough = enough && within(view.blue.left, frame.left_valid) && within(view.blue.right, frame.right_valid);
  const cv::Rect whole(cv::Point(), frame.left.size());
  const bool partial = frame.left_valid != whole || frame.right_valid != whole;
  if (partial && enough) ++region_frames_;
  if (!enough) {
    ++whole_rereads_;
    // The same instant in whole images (a simulator redraws it), searched from the same memory.
    tracker_ = before;
    if (const rig::Status s = rig_.stereo().read(frame); !s && s.code() != rig::StatusCode::kStale) {
      // As a tick without a frame: nothing seen, the status says why.
      view.status = s;
      view.red = view.blue = {};
      count_failure(s);
      return;
    }
    search();
  }
  // Next tick's regions: every searched LED's local window, or whole images while one is lost.
  next_left_ = next_right_ = cv::Rect();
  const cv::Size size = frame.left.size();
  cv::Rect regions[2];
  for (const vision::Eye eye : {vision::Eye::kLeft, vision::Eye::kRight}) {
    cv::Rect& r = regions[static_cast<int>(eye)];
    for (const vision::Led led : {vision::Led::kRed, vision::Led::kBlue}) {
      if (led == vision::Led::kBlue && !search_target_) continue;
      const std::optional<Eigen::Vector2d> last = tracker_.last_position(eye, led);
      if (!last) return;
      const cv::Rect reach = tracker_.detector().local_reach(*last, size);
      r = r.empty() ? reach : r | reach;
    }
  }
  next_left_ = regions[0];
  next_right_ = regions[1];
}

TickView HandEyeLoop::settle(int max_ticks, int hold) {
  TickView view;
  int fixated_in_a_row = 0;
  for (int t = 0; t < max_ticks; ++t) {
    view = tick();
    fixated_in_a_row = view.fixation.fixated ? fixated_in_a_row + 1 : 0;
    if (fixated_in_a_row >= hold) break;
  }
  return view;
}

}  // namespace eyehand::protocols
