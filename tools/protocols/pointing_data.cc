#include "tools/protocols/pointing_data.h"
#include "model/core/number_text.h"
#include "tools/protocols/require.h"

#include "learner/regressor.h"
#include "learner/restarts.h"
#include "tools/protocols/hebbian_samples.h"
#include "tools/protocols/progress.h"
#include "vision/led_detector.h"
#include "vision/stereo_geometry.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace eyehand::protocols {

BallCube rig_ball_cube(const rig::RigConfig& rig) {
  BallCube cube;
  if (rig.pointing_cube) {
    cube.lo = rig.pointing_cube->lo;
    cube.hi = rig.pointing_cube->hi;
  }
  return cube;
}

namespace {

void check_status(const rig::Status& s, const std::string& what) {
  if (!s) throw std::runtime_error("pointing collection: " + what + ": " + s.to_string());
}

// World (m) -> pixel (u, v) in the camera whose optical frame is world_T_camera.
Eigen::Vector3d pixel_in_camera(const rig::StereoSpec& spec, const Eigen::Isometry3d& world_T_camera, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = world_T_camera.inverse() * p;
  return {spec.cx + spec.fx * c.x() / c.z(), spec.cy + spec.fy * c.y() / c.z(), c.z()};
}

// Seeded Gaussian pixel errors (u, v). Box-Muller on the raw 64-bit draws rather than
// std::normal_distribution, whose algorithm differs between standard libraries.
class DetectionNoise {
 public:
  DetectionNoise(double stddev_px, std::uint64_t seed) : stddev_(stddev_px), rng_(seed) {}
  Eigen::Vector2d draw() {
    constexpr double kScale = 1.0 / 9007199254740992.0;                     // 2^-53
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * kScale;  // (0, 1]
    const double u2 = static_cast<double>(rng_() >> 11) * kScale;          // [0, 1)
    const double radius = stddev_ * std::sqrt(-2.0 * std::log(u1));
    return {radius * std::cos(2 * M_PI * u2), radius * std::sin(2 * M_PI * u2)};
  }

 private:
  double stddev_;
  std::mt19937_64 rng_;
};

}  // namespace

void PointingCollectionConfig::validate() const {
  auto bad = [](const std::string& field, double value) {
    throw std::invalid_argument("pointing collection: " + field + " = " + exact_number(value) + " is not valid");
  };
  if (samples < 2) bad("samples", samples);
  if (test_samples < 1 || test_samples >= samples) bad("test_samples", test_samples);
  cube.validate();
  hand_eye.validate();
  if (fixation_max_ticks < 1) bad("fixation_max_ticks", fixation_max_ticks);
  if (!(image_margin_px >= 0)) bad("image_margin_px", image_margin_px);
  if (drive_max_ticks < 1) bad("drive_max_ticks", drive_max_ticks);
  if (!(drive_tolerance_rad > 0)) bad("drive_tolerance_rad", drive_tolerance_rad);
  if (max_redraws < 1) bad("max_redraws", max_redraws);
  if (!(detection_noise_px >= 0) || !std::isfinite(detection_noise_px)) bad("detection_noise_px", detection_noise_px);
  if (teacher_own_detection && detection_noise_px == 0)
    throw std::invalid_argument("pointing collection: teacher_own_detection needs detection_noise_px > 0 (without "
                                "noise the teacher's detection is the recorded one)");
  if (presentation_max_ticks < 1) bad("presentation_max_ticks", presentation_max_ticks);
  if (presentation_still_ticks < 1) bad("presentation_still_ticks", presentation_still_ticks);
  if (!(presentation_still_m > 0) || !std::isfinite(presentation_still_m)) bad("presentation_still_m", presentation_still_m);
  if (!(presentation_min_move_m >= 0) || !std::isfinite(presentation_min_move_m))
    bad("presentation_min_move_m", presentation_min_move_m);
}

std::vector<int> PointingDataset::train_rows() const {
  std::vector<int> out;
  for (int i = 0; i < size(); ++i)
    if (!test[i]) out.push_back(i);
  return out;
}

std::vector<int> PointingDataset::test_rows() const {
  std::vector<int> out;
  for (int i = 0; i < size(); ++i)
    if (test[i]) out.push_back(i);
  return out;
}

void PointingDataset::resize(int n) {
  pixels.resize(n, 4);
  ball_true.resize(n, 3);
  ball_triangulated.resize(n, 3);
  head_joints.resize(n, 2);
  fixation.resize(n, 3);
  joints.resize(n, kPointingArmJoints);
  joints_measured.resize(n, kPointingArmJoints);
  hand.resize(n, 3);
  hand_fk.resize(n, 3);
  ik_error.resize(n);
  stamp_s.resize(n);
  drive_ticks.resize(n);
  test.assign(n, 0);
}

Eigen::MatrixXd select_rows(const Eigen::MatrixXd& m, const std::vector<int>& rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = m.row(rows[i]);
  return out;
}

PointingDataset collect_pointing_data(rig::Rig& rig, const PointingTeacher& teacher,
                                      const PointingCollectionConfig& config, bool progress) {
  config.validate();
  require(rig.lifecycle_state() == rig::LifecycleState::kActive, "pointing collection: the rig is not active");
  require(rig.has_stereo(), "pointing collection: the rig has no stereo camera");
  const bool can_place = rig.target_placer() != nullptr && rig.ground_truth() != nullptr;
  const bool placed = config.ball_source == BallSource::kPlaced || (config.ball_source == BallSource::kAuto && can_place);
  if (placed) {
    require(rig.target_placer() != nullptr,
            "pointing collection: the rig cannot place the ball (no target placer): use ball_source presented");
    require(rig.ground_truth() != nullptr, "pointing collection: placed balls need the rig's ground truth (it has none): "
                                           "use ball_source presented");
  }
  rig::TargetPlacer* placer = placed ? rig.target_placer() : nullptr;
  rig::GroundTruth* truth = placed ? rig.ground_truth() : nullptr;
  auto ask = [&](int sample) {
    if (!placed && config.ask_for_ball) config.ask_for_ball(sample);
  };
  const auto wall_start = std::chrono::steady_clock::now();

  // The rig's arm and gaze groups (its roles); teacher joint i is arm group joint arm_index[i].
  const RigRoles roles = resolve_roles(rig);
  const std::string arm_group = roles.joints.arm_group, gaze_group = roles.joints.gaze_group;
  rig::JointGroup& arm = rig.joint_group(arm_group);
  rig::JointGroup& head = rig.joint_group(gaze_group);
  const rig::JointGroupSpec& arm_spec = arm.spec();
  std::vector<std::size_t> arm_index;
  for (const auto& name : teacher.config().arm_joints) arm_index.push_back(arm_spec.index(name));
  const std::size_t pan = head.spec().index(teacher.config().pan_joint);
  const std::size_t tilt = head.spec().index(teacher.config().tilt_joint);
  std::vector<double> start = arm.last_command();
  for (int i = 0; i < kPointingArmJoints; ++i) start[arm_index[i]] = teacher.start_posture()[i];
  // The cyclopean camera's pose at a head posture: ground truth when placed, else the
  // forward kinematics of the measured pan and tilt.
  auto camera_pose_at = [&](const Eigen::Vector2d& head) {
    if (!truth) return teacher.camera_pose(head[0], head[1]);
    Eigen::Isometry3d pose;
    check_status(truth->link_pose(teacher.config().camera_frame, pose), "camera pose");
    return pose;
  };
  // A group's state after a step. Presented balls mean a rig like hardware, whose run is
  // recorded by observations only: every such tick is observed, so that a replay of the
  // recording decides as the live run did. Placed balls (a simulator) read the group alone
  // and spare the render.
  rig::Observation obs;
  auto state_after_step = [&](rig::JointGroup& group, rig::JointGroupState& state) {
    if (placed) {
      check_status(group.read(state), group.name() + " state");
      return;
    }
    const rig::Status observed = rig.observe(obs);
    if (observed.code() == rig::StatusCode::kDeviceError) check_status(observed, "observe");
    for (const rig::GroupObservation& g : obs.joints)
      if (g.name == group.name()) {
        check_status(g.status, group.name() + " state");
        state = g.state;
      }
  };
  auto measured_head = [&] {
    rig::JointGroupState head_state;
    check_status(head.read(head_state), "head state");
    return Eigen::Vector2d(head_state.position.at(pan), head_state.position.at(tilt));
  };

  // 1. The head fixates the cube's centre (the ball shown there) and then holds still.
  HandEyeConfig hand_eye = config.hand_eye;
  hand_eye.joints.home = start;
  HandEyeLoop loop(rig, hand_eye);
  loop.command_arm({start[arm_spec.index(loop.config().joints.joint0)], start[arm_spec.index(loop.config().joints.joint1)]});
  if (placer) check_status(placer->place(config.cube.centre()), "placing the ball");
  ask(-1);
  // The head turns towards the workspace (the robot knows where it is) until both eyes
  // see the ball, then the fixation loop centres it.
  const Eigen::Vector3d look = teacher.fixating_head_posture(config.cube.centre());
  loop.follow(std::nullopt);
  loop.command_head({look[0], look[1]});
  const int look_ticks = placed ? config.fixation_max_ticks : config.presentation_max_ticks;
  for (int t = 0; t < look_ticks; ++t) {
    const TickView v = loop.tick();
    if (v.blue.seen_by_both() && (v.head - Eigen::Vector2d(look[0], look[1])).cwiseAbs().maxCoeff() < 0.02) break;
  }
  loop.follow(vision::Led::kBlue);
  const TickView fixated = loop.settle(config.fixation_max_ticks);
  if (!fixated.fixation.fixated)
    throw std::runtime_error("pointing collection: the head did not fixate the cube centre within " +
                             std::to_string(config.fixation_max_ticks) + " ticks (last error " +
                             exact_number(fixated.fixation.error_px) + " px, status " + fixated.status.to_string() + ")" +
                             (placed ? "" : "; a presented ball must be shown at the cube centre first"));
  const std::vector<double> head_hold = head.last_command();

  // 2. Every corner of the cube must be inside both images at that posture (each eye
  // half the baseline from the cyclopean frame along its x axis).
  const rig::StereoSpec& spec = rig.stereo().spec();
  Eigen::Isometry3d left_pose, right_pose;
  if (truth) {
    check_status(truth->link_pose(truth->left_camera_frame(), left_pose), "left camera pose");
    check_status(truth->link_pose(truth->right_camera_frame(), right_pose), "right camera pose");
  } else {
    const Eigen::Isometry3d cyclopean = camera_pose_at(measured_head());
    left_pose = cyclopean * Eigen::Translation3d(-spec.baseline_m / 2, 0, 0);
    right_pose = cyclopean * Eigen::Translation3d(spec.baseline_m / 2, 0, 0);
  }
  double margin = 1e9;
  for (const Eigen::Vector3d& corner : config.cube.corners()) {
    for (const Eigen::Isometry3d* pose : {&left_pose, &right_pose}) {
      const Eigen::Vector3d px = pixel_in_camera(spec, *pose, corner);
      const double m = std::min({px.x() + 0.5, spec.width - 0.5 - px.x(), px.y() + 0.5, spec.height - 0.5 - px.y()});
      if (!(px.z() > 0) || m < config.image_margin_px) {
        std::ostringstream os;
        os << "pointing collection: cube corner (" << corner.transpose() << ") m projects to (" << px.x() << ", "
           << px.y() << ") px, not " << config.image_margin_px << " px inside the " << spec.width << " x " << spec.height
           << " image; choose another cube";
        throw std::runtime_error(os.str());
      }
      margin = std::min(margin, m);
    }
  }

  // 3. The samples.
  PointingDataset data;
  data.resize(config.samples);
  vision::LedDetector detector(config.hand_eye.detector);
  const vision::StereoGeometry& geometry = spec;
  std::mt19937_64 rng(config.seed);
  // Generators of their own, so that the balls and the split do not depend on the noise,
  // nor the recorded pixels on whether the teacher detects apart.
  DetectionNoise detection_noise(config.detection_noise_px, learner::restart_seed(config.seed, 1 << 21));
  DetectionNoise teacher_noise(config.detection_noise_px, learner::restart_seed(config.seed, 1 << 22));
  std::vector<double> arm_command = start;
  rig::JointGroupState arm_state;
  long ticks = 0, redraws = 0, drive_timeouts = 0, presentation_ticks = 0;
  double max_drive_error = 0;
  // One control tick holding the arm and the head; the ball in both images, triangulated
  // (camera frame), or false.
  vision::StereoLedObservation seen;
  vision::StereoPoint point;
  auto look_once = [&] {
    check_status(rig.write(arm_group, rig::JointCommand::position(arm_command)), "arm command");
    check_status(rig.write(gaze_group, rig::JointCommand::position(head_hold)), "head command");
    check_status(rig.step(), "step");
    ++ticks;
    const rig::Status observed = rig.observe(obs);
    if (!obs.has_frame) {
      if (observed.code() == rig::StatusCode::kDeviceError) check_status(observed, "observe");
      return false;
    }
    seen.left = detector.detect_full(obs.frame.left, vision::Led::kBlue);
    seen.right = detector.detect_full(obs.frame.right, vision::Led::kBlue);
    if (seen.seen_by_both()) point = vision::triangulate(geometry, seen.left.pixel, seen.right.pixel);
    return seen.seen_by_both() && point.valid();
  };
  // The previous sample's ball (camera frame at the held posture): the cube centre first.
  Eigen::Vector3d previous_ball = fixated.blue_point.valid() ? fixated.blue_point.position_m : Eigen::Vector3d::Zero();
  ProgressBar bar(placed ? "pointing: collecting" : "pointing: collecting presented balls", config.samples);
  for (int n = 0; n < config.samples; ++n) {
    Eigen::Vector3d ball = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    if (placed) {
      for (int misses = 0;;) {
        ball = config.cube.draw(rng);
        check_status(placer->place(ball), "placing the ball");
        if (look_once()) break;
        ++redraws;
        if (++misses >= config.max_redraws)
          throw std::runtime_error("pointing collection: the ball was not seen by both cameras in " +
                                   std::to_string(misses) + " draws in a row (last at " + exact_number(ball.x()) + ", " +
                                   exact_number(ball.y()) + ", " + exact_number(ball.z()) + " m)");
      }
    } else {
      ask(n);
      Eigen::Vector3d last{0, 0, 0};
      int still = 0, t = 0;
      for (;; ++t) {
        if (t >= config.presentation_max_ticks)
          throw std::runtime_error("pointing collection: ball " + std::to_string(n) + " was not presented within " +
                                   std::to_string(config.presentation_max_ticks) +
                                   " ticks (seen by both cameras, still, at least " +
                                   exact_number(config.presentation_min_move_m) + " m from the previous ball)");
        if (!look_once()) {
          still = 0;
          continue;
        }
        still = (still > 0 && (point.position_m - last).norm() < config.presentation_still_m) ? still + 1 : 1;
        last = point.position_m;
        if (still >= config.presentation_still_ticks &&
            (point.position_m - previous_ball).norm() >= config.presentation_min_move_m)
          break;
      }
      presentation_ticks += t + 1;
      previous_ball = point.position_m;
    }
    Eigen::Vector2d head_now(obs.joint_state(gaze_group).position.at(pan), obs.joint_state(gaze_group).position.at(tilt));
    if (config.fixate_each_ball) {
      // The head fixates this ball (the arm meanwhile returns to the start posture), and
      // the pixels are read there; afterwards it goes back to the cube-centre posture.
      loop.follow(vision::Led::kBlue);
      const TickView v = loop.settle(config.fixation_max_ticks);
      loop.follow(std::nullopt);
      if (v.fixation.fixated && v.blue_point.valid()) {
        seen = v.blue;
        point = v.blue_point;
        head_now = v.head;
      } else {
        ++redraws;
      }
    }
    if (config.detection_noise_px > 0) {
      // The recorded pair gets its detection error. The teacher triangulates that pair, or
      // with teacher_own_detection a pair of its own; a pair that no longer triangulates in
      // front of the cameras (never seen) is drawn again.
      const vision::StereoLedObservation clean = seen;
      auto noisy = [&](DetectionNoise& noise, Eigen::Vector2d& left, Eigen::Vector2d& right) {
        left = clean.left.pixel + noise.draw();
        right = clean.right.pixel + noise.draw();
      };
      noisy(detection_noise, seen.left.pixel, seen.right.pixel);
      Eigen::Vector2d left = seen.left.pixel, right = seen.right.pixel;
      for (int tries = 0;; ++tries) {
        if (config.teacher_own_detection) noisy(teacher_noise, left, right);
        point = vision::triangulate(geometry, left, right);
        if (point.valid()) break;
        if (tries == 100)
          throw std::runtime_error("pointing collection: detection_noise_px = " + exact_number(config.detection_noise_px) +
                                   " puts ball " + std::to_string(n) + " behind the cameras in 100 draws");
        if (!config.teacher_own_detection) {
          noisy(detection_noise, seen.left.pixel, seen.right.pixel);
          left = seen.left.pixel, right = seen.right.pixel;
        }
      }
    }
    const Eigen::Vector3d triangulated = camera_pose_at(head_now) * point.position_m;
    data.pixels.row(n) << seen.left.pixel.x(), seen.left.pixel.y(), seen.right.pixel.x(), seen.right.pixel.y();
    data.ball_true.row(n) = ball.transpose();
    data.ball_triangulated.row(n) = triangulated.transpose();
    data.head_joints.row(n) = head_now.transpose();
    data.fixation.row(n) = teacher.fixating_head_posture(triangulated).transpose();
    data.stamp_s[n] = obs.frame.stamp.seconds();

    // The teacher reaches for the triangulated ball; the arm is driven to that posture.
    const TeacherSolution s = teacher.solve(triangulated);
    for (int i = 0; i < kPointingArmJoints; ++i) arm_command[arm_index[i]] = s.joints[i];
    check_status(rig.write(arm_group, rig::JointCommand::position(arm_command)), "arm command");
    int t = 0;
    double error = 0;
    for (; t < config.drive_max_ticks; ++t) {
      check_status(rig.write(gaze_group, rig::JointCommand::position(head_hold)), "head command");
      check_status(rig.step(), "step");
      ++ticks;
      state_after_step(arm, arm_state);
      error = 0;
      for (int i = 0; i < kPointingArmJoints; ++i)
        error = std::max(error, std::abs(arm_state.position[arm_index[i]] - s.joints[i]));
      if (error < config.drive_tolerance_rad) break;
    }
    if (t == config.drive_max_ticks) ++drive_timeouts;
    if (config.fixate_each_ball) {
      loop.command_head({head_hold[pan], head_hold[tilt]});
      for (int k = 0; k < config.fixation_max_ticks; ++k) {
        check_status(rig.write(arm_group, rig::JointCommand::position(arm_command)), "arm command");
        check_status(rig.write(gaze_group, rig::JointCommand::position(head_hold)), "head command");
        check_status(rig.step(), "step");
        ++ticks;
        rig::JointGroupState head_state;
        state_after_step(head, head_state);
        if (std::max(std::abs(head_state.position[pan] - head_hold[pan]), std::abs(head_state.position[tilt] - head_hold[tilt])) < 2e-3)
          break;
      }
    }
    max_drive_error = std::max(max_drive_error, error);
    Eigen::VectorXd measured(kPointingArmJoints);
    for (int i = 0; i < kPointingArmJoints; ++i) measured[i] = arm_state.position[arm_index[i]];
    Eigen::Vector3d hand;
    if (truth) {
      Eigen::Isometry3d hand_link;
      check_status(truth->link_pose(teacher.config().hand_link, hand_link), "hand position");
      hand = hand_link * teacher.config().hand_offset;
    } else {
      hand = teacher.hand_position(measured);
    }
    data.joints.row(n) = s.joints.transpose();
    data.joints_measured.row(n) = measured.transpose();
    data.hand.row(n) = hand.transpose();
    data.hand_fk.row(n) = s.hand.transpose();
    data.ik_error[n] = s.error_m;
    data.drive_ticks[n] = t + 1;
    if (progress) bar.update(n + 1);
  }
  if (progress) bar.finish();
  if (placer) (void)placer->hide();
  data.info["ball_source"] = placed ? "placed" : "presented";
  data.info["camera_pose_source"] = truth ? "ground truth" : "forward kinematics of the measured head joints";
  data.info["hand_source"] = truth ? "ground truth" : "forward kinematics of the measured arm joints";
  if (!placed) data.info["presentation_ticks"] = presentation_ticks;

  // 4. The test samples: a seeded random subset.
  std::vector<int> order(config.samples);
  for (int i = 0; i < config.samples; ++i) order[i] = i;
  std::mt19937_64 split_rng(learner::restart_seed(config.seed, 1 << 20));
  learner::portable_shuffle(order, split_rng);
  for (int i = 0; i < config.test_samples; ++i) data.test[order[i]] = 1;

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  data.info["seed"] = config.seed;
  data.info["fixate_each_ball"] = config.fixate_each_ball;
  data.info["detection_noise_px"] = config.detection_noise_px;
  data.info["teacher_own_detection"] = config.teacher_own_detection;
  data.info["cube_lo_m"] = {config.cube.lo.x(), config.cube.lo.y(), config.cube.lo.z()};
  data.info["cube_hi_m"] = {config.cube.hi.x(), config.cube.hi.y(), config.cube.hi.z()};
  data.info["cube_nearest_to_shoulder_m"] = config.cube.distance_from(teacher.shoulder());
  data.info["shoulder_m"] = {teacher.shoulder().x(), teacher.shoulder().y(), teacher.shoulder().z()};
  data.info["head_posture_rad"] = head_hold;
  data.info["fixation_ticks"] = loop.ticks();
  data.info["fixation_error_px"] = fixated.fixation.error_px;
  data.info["cube_corner_image_margin_px"] = margin;
  data.info["teacher_start_posture_rad"] = std::vector<double>(teacher.start_posture().data(), teacher.start_posture().data() + kPointingArmJoints);
  data.info["teacher_reach_radius_m"] = teacher.config().reach_radius_m;
  data.info["redraws_not_seen"] = redraws;
  data.info["drive_timeouts"] = drive_timeouts;
  data.info["max_drive_error_rad"] = max_drive_error;
  data.info["control_ticks"] = ticks + loop.ticks();
  data.info["wall_s"] = wall;
  return data;
}

}  // namespace eyehand::protocols
