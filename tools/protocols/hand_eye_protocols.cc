#include "tools/protocols/hand_eye_protocols.h"
#include "tools/protocols/draws.h"
#include "tools/protocols/require.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace eyehand::protocols {
namespace {

void report(const Progress& progress, long done, long total) {
  if (progress) progress(done, total);
}

// Ticks until the arm is at `q` and (when following) the LED is fixated, for `hold`
// consecutive ticks, or `max_ticks` pass.
TickView settle_at(HandEyeLoop& loop, const Eigen::Vector2d& q, int max_ticks, bool need_fixation, int hold = 3) {
  loop.command_arm(q);
  TickView view;
  int good = 0;
  for (int t = 0; t < max_ticks; ++t) {
    view = loop.tick();
    const bool arrived = (view.arm - q).cwiseAbs().maxCoeff() < kArmArrivedRad;
    const bool fixated = !need_fixation || view.fixation.fixated;
    good = arrived && fixated ? good + 1 : 0;
    if (good >= hold) break;
  }
  return view;
}

// Stage 1 learns (pan, tilt, vergence) -> (joint 0, joint 1).
SampleSet stage1_samples(int capacity) {
  SampleSet samples;
  samples.sensory_names = {"pan_rad", "tilt_rad", "vergence_rad"};
  samples.motor_names = {"joint0_rad", "joint1_rad"};
  samples.reserve(capacity);
  return samples;
}

Eigen::Vector2d clamp_to(const Eigen::Vector2d& q, const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) {
  return q.cwiseMax(lower).cwiseMin(upper);
}

}  // namespace

void Stage1Protocol::validate() const {
  require(training_samples > 0, "stage1: training_samples must be positive");
  require(test_poses > 0, "stage1: test_poses must be positive");
  require(settle_ticks > 0 && warmup_ticks >= 0, "stage1: settle_ticks must be positive, warmup_ticks non-negative");
  require(max_fixation_error_px > 0, "stage1: max_fixation_error_px must be positive");
  motion.validate();
}

void Stage2Protocol::validate() const {
  require(origins > 0, "stage2: origins must be positive");
  require(samples_per_origin > 0, "stage2: samples_per_origin must be positive");
  require(settle_ticks > 0, "stage2: settle_ticks must be positive");
  require((lower.array() < upper.array()).all(), "stage2: lower must be below upper");
  motion.validate();
}

void ReachProtocol::validate() const {
  require(tests > 0, "reach: tests must be positive");
  require(place_ticks > 0 && start_ticks > 0 && stage1_ticks > 0, "reach: tick budgets must be positive");
  require(stage2_max_ticks >= 0 && stage2_patience > 0, "reach: stage-2 budgets must be positive");
  require(success_px > 0, "reach: success_px must be positive");
  require(stage2_gain > 0 && stage2_gain <= 1, "reach: stage2_gain must be in (0, 1]");
  require(margin >= 0 && ((upper - lower).array() > 2 * margin).all(), "reach: margin leaves no range");
}

Eigen::Vector3d pixel_differences(const Eigen::Vector2d& target_left, const Eigen::Vector2d& target_right,
                                  const Eigen::Vector2d& hand_left, const Eigen::Vector2d& hand_right) {
  const Eigen::Vector2d left = target_left - hand_left;
  const Eigen::Vector2d right = target_right - hand_right;
  return {0.5 * (left.y() + right.y()), left.x(), right.x()};
}

SampleSet collect_stage1_training(HandEyeLoop& loop, const Stage1Protocol& protocol, const Progress& progress,
                                  SampleSet* as_read) {
  protocol.validate();
  loop.search_target(false);  // the hand LED only
  SampleSet samples = stage1_samples(protocol.training_samples);
  if (as_read) *as_read = stage1_samples(protocol.training_samples);

  Stage1Motion motion(protocol.motion, protocol.motion.lower, protocol.seed);
  loop.follow(vision::Led::kRed);
  settle_at(loop, motion.current(), std::max(protocol.warmup_ticks, 1), true);
  const long max_ticks = 3L * protocol.training_samples;
  for (long t = 0; t < max_ticks && samples.size() < protocol.training_samples; ++t) {
    loop.command_arm(motion.next());
    const TickView view = loop.tick();
    if (view.status && view.fixation.valid && view.fixation.error_px <= protocol.max_fixation_error_px) {
      samples.add(view.fixating_posture, view.arm, view.stamp_s);
      if (as_read) as_read->add({view.head[0], view.head[1], view.fixating_posture[2]}, view.arm, view.stamp_s);
    }
    report(progress, samples.size(), protocol.training_samples);
  }
  samples.shrink();
  if (as_read) as_read->shrink();
  return samples;
}

SampleSet collect_stage1_test(HandEyeLoop& loop, const Stage1Protocol& protocol, const Progress& progress) {
  protocol.validate();
  loop.search_target(false);  // the hand LED only
  SampleSet samples = stage1_samples(protocol.test_poses);
  std::mt19937_64 rng(test_seed(protocol.seed, TestDraw::stage1_poses));  // a test draw (draws.h)
  loop.follow(vision::Led::kRed);
  for (int k = 0; k < protocol.test_poses; ++k) {
    const Eigen::Vector2d q = uniform_in_box(protocol.motion.lower, protocol.motion.upper, rng);
    const TickView view = settle_at(loop, q, protocol.settle_ticks, true);
    if (view.status && view.fixation.valid) samples.add(view.fixating_posture, view.arm, view.stamp_s, k);
    report(progress, k + 1, protocol.test_poses);
  }
  samples.shrink();
  return samples;
}

SampleSet collect_stage2(HandEyeLoop& loop, const Stage2Protocol& protocol, const Progress& progress) {
  protocol.validate();
  loop.search_target(false);  // the hand LED only
  SampleSet samples;
  samples.sensory_names = {"dy_px", "dx_left_px", "dx_right_px"};
  samples.motor_names = {"djoint0_rad", "djoint1_rad"};
  samples.reserve(protocol.origins * protocol.samples_per_origin);
  Stage2Draws draws(protocol);
  const long total = static_cast<long>(protocol.origins) * protocol.samples_per_origin;
  for (int o = 0; o < protocol.origins; ++o) {
    const Eigen::Vector2d q0 = draws.next_origin();
    loop.follow(vision::Led::kRed);
    const TickView origin = settle_at(loop, q0, protocol.settle_ticks, true);
    loop.follow(std::nullopt);  // the head stays still from here on
    samples.origins.push_back(origin.arm);
    if (!origin.red.seen_by_both()) continue;
    Stage2Motion motion = draws.walk(o, origin.arm);
    // The even walk starts at a drawn change: the arm goes there first, unsampled, so
    // that no sample is taken on the way.
    if (protocol.motion.walk == Stage2Walk::kEvenChanges)
      settle_at(loop, motion.current(), protocol.settle_ticks, false);
    int collected = 0;
    for (int t = 0; t < 3 * protocol.samples_per_origin && collected < protocol.samples_per_origin; ++t) {
      loop.command_arm(motion.next());
      const TickView view = loop.tick();
      if (!view.status || !view.red.seen_by_both()) continue;
      // "target" = where the hand is now, "hand" = where it was at the origin: the joint
      // change that took it there is what stage 2 must output for that difference.
      samples.add(pixel_differences(view.red.left.pixel, view.red.right.pixel, origin.red.left.pixel,
                                    origin.red.right.pixel),
                  view.arm - origin.arm, view.stamp_s, o);
      ++collected;
      report(progress, samples.size(), total);
    }
  }
  samples.shrink();
  return samples;
}

std::vector<ReachTrial> run_reaching(HandEyeLoop& loop, const learner::HebbianNetwork& stage1,
                                     const learner::HebbianNetwork& stage2, const ReachProtocol& protocol,
                                     const Progress& progress) {
  protocol.validate();
  rig::TargetPlacer* placer = loop.rig().target_placer();
  rig::GroundTruth* truth = loop.rig().ground_truth();
  const bool can_place = placer && truth;
  if (protocol.target == ReachTarget::kPlacedLed && !can_place)
    throw std::runtime_error("reaching with target: placed_led needs a rig that can place the target and knows "
                             "where the hand is (a simulated rig); use target: remembered_hand on this rig");
  const bool place_led = protocol.target == ReachTarget::kPlacedLed ||
                         (protocol.target == ReachTarget::kAuto && can_place);
  const Eigen::Vector2d lower = protocol.lower.array() + protocol.margin;
  const Eigen::Vector2d upper = protocol.upper.array() - protocol.margin;
  const Eigen::Vector2d joint_lower = loop.arm_lower(), joint_upper = loop.arm_upper();
  std::mt19937_64 rng(protocol.seed);
  std::vector<ReachTrial> trials;
  for (int k = 0; k < protocol.tests; ++k) {
    ReachTrial trial;
    // The hand at a known joint pair, the head fixating it: that is the target.
    if (place_led) (void)placer->hide();
    loop.search_target(false);  // until a target is placed
    loop.follow(vision::Led::kRed);
    const Eigen::Vector2d wanted = uniform_in_box(lower, upper, rng);
    const TickView placed = settle_at(loop, wanted, protocol.place_ticks, !place_led);
    trial.target_joints = placed.arm;
    Eigen::Vector3d target_posture;
    Eigen::Vector2d target_left, target_right;
    if (place_led) {
      // The blue LED where the hand LED is; from the start posture the head finds it.
      const rig::ExperimentRoles& roles = loop.roles().named;
      Eigen::Isometry3d marker_link;
      const bool known = static_cast<bool>(truth->link_pose(roles.marker_link, marker_link));
      if (!known || !placer->place(marker_link * roles.marker_offset)) {
        trials.push_back(trial);
        continue;
      }
      loop.search_target(true);
      loop.follow(vision::Led::kBlue);
      const TickView fixated = settle_at(loop, protocol.lower, protocol.start_ticks, true);
      loop.search_target(false);  // its image positions are the target from here on
      trial.target_fixated = fixated.fixation.fixated;
      if (!fixated.fixation.valid || !fixated.blue.seen_by_both()) {
        trials.push_back(trial);
        report(progress, k + 1, protocol.tests);
        continue;
      }
      target_posture = fixated.fixating_posture;
      target_left = fixated.blue.left.pixel;
      target_right = fixated.blue.right.pixel;
      loop.follow(std::nullopt);  // the head stays still from here on
    } else {
      // Remembered: the head holds the posture that fixates the hand here, the hand's
      // image positions are the target, and the arm goes back to the start.
      trial.target_fixated = placed.fixation.fixated;
      if (!placed.fixation.valid || !placed.red.seen_by_both()) {
        trials.push_back(trial);
        report(progress, k + 1, protocol.tests);
        continue;
      }
      target_posture = placed.fixating_posture;
      target_left = placed.red.left.pixel;
      target_right = placed.red.right.pixel;
      loop.follow(std::nullopt);
      settle_at(loop, protocol.lower, protocol.start_ticks, false);
    }
    // Stage 1: head posture -> joints.
    trial.stage1_joints = clamp_to(stage1.predict(target_posture), joint_lower, joint_upper);
    TickView view = settle_at(loop, trial.stage1_joints, protocol.stage1_ticks, false);

    // Stage 2, every tick: pixel differences -> joint change from where the arm is,
    // until the differences stop shrinking; the best posture seen is kept.
    double best_norm = std::numeric_limits<double>::infinity();
    Eigen::Vector3d best_pixels = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    Eigen::Vector2d best_joints = view.arm;
    int since_best = 0;
    for (int t = 0; t <= protocol.stage2_max_ticks && since_best < protocol.stage2_patience; ++t) {
      if (!view.red.seen_by_both()) break;
      trial.hand_seen = true;
      const Eigen::Vector3d d = pixel_differences(target_left, target_right, view.red.left.pixel, view.red.right.pixel);
      trial.pixel_history.push_back(d);
      if (d.norm() < best_norm) {
        best_norm = d.norm();
        best_pixels = d;
        best_joints = view.arm;
        since_best = 0;
      } else {
        ++since_best;
      }
      if (t == protocol.stage2_max_ticks) break;
      loop.command_arm(clamp_to(view.arm + protocol.stage2_gain * stage2.predict(d), joint_lower, joint_upper));
      view = loop.tick();
      trial.stage2_ticks = t + 1;
    }
    if (trial.hand_seen && (view.arm - best_joints).norm() > 0)
      view = settle_at(loop, best_joints, protocol.stage1_ticks, false);
    trial.final_joints = view.arm;
    trial.final_pixels = best_pixels;
    trial.success = trial.hand_seen && best_pixels.allFinite() &&
                    best_pixels.cwiseAbs().maxCoeff() <= protocol.success_px;
    trials.push_back(trial);
    report(progress, k + 1, protocol.tests);
  }
  if (place_led) (void)placer->hide();
  return trials;
}

std::string FixationTally::text() const {
  return "the hand was fixated in " + std::to_string(fixated) + " of " + std::to_string(ticks) +
         " ticks (seen by both eyes in " + std::to_string(hand_seen) + ")";
}

void require_samples(const SampleSet& samples, const FixationTally& tally, const std::string& what,
                     const RigRoles& roles) {
  if (samples.size() > 0) return;
  const rig::ExperimentRoles& r = roles.named;
  throw std::runtime_error(what + ": " + tally.text() + ", so there are no samples. Is the hand marker (link '" +
                           r.marker_link + "', " + rig::to_string(r.marker_color) +
                           ") in view of both cameras from the gaze start, and do the joints '" + r.pan_joint +
                           "' and '" + r.tilt_joint + "' turn the cameras (experiments: in the rig file)?");
}

const char* reach_target_name(ReachTarget target) {
  switch (target) {
    case ReachTarget::kAuto: return "auto";
    case ReachTarget::kPlacedLed: return "placed_led";
    case ReachTarget::kRememberedHand: return "remembered_hand";
  }
  return "?";
}

}  // namespace eyehand::protocols
