// The first paper's procedures (section V, SPEC section 4) as sample collections on a
// HandEyeLoop, and the merged closed-loop reaching. Training the networks on the samples
// is the learner's job (learner/hebbian_network.h).
#pragma once

#include "learner/hebbian_network.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/hebbian_samples.h"
#include "tools/protocols/trajectories.h"

#include <cstdint>
#include <functional>

namespace eyehand::protocols {

// Called with (done, total) as a protocol advances; may be empty.
using Progress = std::function<void(long done, long total)>;

struct Stage1Protocol {
  int training_samples = 7000;  // one weight update per sample (paper: about 7,000)
  int test_poses = 200;         // static poses for the evaluation
  int settle_ticks = 100;       // per test pose: ticks allowed to reach it and fixate
  int warmup_ticks = 75;        // fixating the hand before training starts
  double max_fixation_error_px = 25.0;  // training samples further off are skipped
  Stage1MotionConfig motion;
  std::uint64_t seed = 1;
  void validate() const;
};

// Stage-1 training: the hand LED followed by the head while the arm runs the stage-1
// motion; sensory = fixating posture (pan, tilt, vergence), motor = joints (rad). When
// `as_read` is given it gets the same ticks with the paper's reading instead: the
// measured pan and tilt as the head tracks (a tick behind a moving hand), the same
// vergence.
SampleSet collect_stage1_training(HandEyeLoop& loop, const Stage1Protocol& protocol, const Progress& progress = {},
                                  SampleSet* as_read = nullptr);
// Stage-1 evaluation: random static poses in the motion's range, each fixated, drawn from
// test_seed(protocol.seed, TestDraw::stage1_poses): the test draw of the run seed (draws.h).
SampleSet collect_stage1_test(HandEyeLoop& loop, const Stage1Protocol& protocol, const Progress& progress = {});

struct Stage2Protocol {
  int origins = 45;             // paper: 45 origins
  int samples_per_origin = 100; // paper: 100 updates per origin
  int settle_ticks = 100;       // reaching an origin and fixating the hand there
  Stage2MotionConfig motion;
  Eigen::Vector2d lower{-40.0 * M_PI / 180.0, 45.0 * M_PI / 180.0};  // origin range (rad)
  Eigen::Vector2d upper{30.0 * M_PI / 180.0, 95.0 * M_PI / 180.0};
  std::uint64_t seed = 2;
  void validate() const;
};

// The draws of a stage-2 protocol, one place for every user (collect_stage2, the geometry
// search): the origins in order from protocol.seed, uniform in [lower, upper], and origin
// o's walk (protocol.motion, seed protocol.seed + 1000 + o) around where the arm stands
// there (the measured origin on a rig, the drawn one by exact kinematics).
class Stage2Draws {
 public:
  explicit Stage2Draws(const Stage2Protocol& protocol) : protocol_(protocol), rng_(protocol.seed) {}
  Eigen::Vector2d next_origin() { return uniform_in_box(protocol_.lower, protocol_.upper, rng_); }
  Stage2Motion walk(int origin_index, const Eigen::Vector2d& at) const {
    return Stage2Motion(protocol_.motion, at, protocol_.lower, protocol_.upper,
                        protocol_.seed + 1000 + static_cast<std::uint64_t>(origin_index));
  }

 private:
  Stage2Protocol protocol_;
  std::mt19937_64 rng_;
};

// Stage-2 samples: at each random origin the head fixates the hand and then stays still;
// the arm wanders within +-6 deg. Sensory = (dy, dx_left, dx_right) px of the hand from
// its origin image position (dy: mean of both eyes), motor = joint change from the origin
// (rad). `group` holds the origin index.
SampleSet collect_stage2(HandEyeLoop& loop, const Stage2Protocol& protocol, const Progress& progress = {});

// Where a reaching trial's target comes from.
enum class ReachTarget {
  kAuto,            // kPlacedLed when the rig can place a target and knows the hand, else kRememberedHand
  kPlacedLed,       // the rig's blue target LED put where the hand LED was (needs TargetPlacer + GroundTruth)
  kRememberedHand,  // the paper's way, any rig: the head fixates the hand at the target posture,
                    // the hand LED's image positions are the target, the head holds still
};
const char* reach_target_name(ReachTarget target);

struct ReachProtocol {
  int tests = 100;
  ReachTarget target = ReachTarget::kAuto;
  int place_ticks = 60;          // driving the hand to the target pose to place the target
  int start_ticks = 75;          // back to the start pose while the head finds the target
  int stage1_ticks = 60;         // moving to stage 1's posture until the hand is seen
  // Stage 2 runs every tick, as in the paper: the joint change for the current pixel
  // differences is added to the measured joints and sent; it stops when the differences
  // have not shrunk for `stage2_patience` ticks, or after `stage2_max_ticks`.
  int stage2_max_ticks = 100;
  int stage2_patience = 8;
  // The fraction of stage 2's predicted joint change commanded each tick. 1 is the paper's
  // loop (the whole change); the paper gives no step size ("through on-line control, the
  // error is expected to converge"), and where stage 2 overestimates, the whole change
  // overshoots and the pixel differences alternate in sign from tick to tick.
  double stage2_gain = 1.0;
  double success_px = 10.0;      // all final pixel differences within this
  Eigen::Vector2d lower{-40.0 * M_PI / 180.0, 45.0 * M_PI / 180.0};  // target joint range (rad)
  Eigen::Vector2d upper{30.0 * M_PI / 180.0, 95.0 * M_PI / 180.0};
  double margin = 3.0 * M_PI / 180.0;  // targets drawn this far inside the range
  std::uint64_t seed = 3;
  void validate() const;
};

struct ReachTrial {
  Eigen::Vector2d target_joints{0, 0};   // where the target was placed (rad), the truth
  Eigen::Vector2d stage1_joints{0, 0};   // stage 1's answer (rad)
  Eigen::Vector2d final_joints{0, 0};    // measured at the end (rad)
  Eigen::Vector3d final_pixels{0, 0, 0}; // target - hand (dy, dx_left, dx_right) px at the end
  std::vector<Eigen::Vector3d> pixel_history;  // per stage-2 tick
  bool target_fixated = false;
  bool hand_seen = false;
  bool success = false;
  int stage2_ticks = 0;
};

// Merged closed loop on any rig with an arm, a head and a stereo camera: the target is
// where the hand LED is at a random joint pair (ReachProtocol::target says how it is
// shown); each test starts with both joints at their lower bounds. Throws
// std::runtime_error when kPlacedLed is asked of a rig that cannot place a target.
std::vector<ReachTrial> run_reaching(HandEyeLoop& loop, const learner::HebbianNetwork& stage1,
                                     const learner::HebbianNetwork& stage2, const ReachProtocol& protocol,
                                     const Progress& progress = {});

// What the head did while a protocol collected: ticks, and those on which the hand was
// seen by both eyes and fixated (HandEyeLoop's counters, from one moment to another).
struct FixationTally {
  long ticks = 0, hand_seen = 0, fixated = 0;
  static FixationTally of(const HandEyeLoop& loop) { return {loop.ticks(), loop.hand_seen_ticks(), loop.fixated_ticks()}; }
  FixationTally since(const FixationTally& start) const {
    return {ticks - start.ticks, hand_seen - start.hand_seen, fixated - start.fixated};
  }
  // "the hand was fixated in N of M ticks (seen by both eyes in K)"
  std::string text() const;
};

// Throws std::runtime_error "WHAT: the hand was fixated in N of M ticks (...); no samples"
// with the rig's roles when `samples` is empty: a protocol that saw no hand says so before
// anything trains on nothing.
void require_samples(const SampleSet& samples, const FixationTally& tally, const std::string& what,
                     const RigRoles& roles);

// Target-minus-hand pixel differences (dy, dx_left, dx_right) from the two eyes' positions.
Eigen::Vector3d pixel_differences(const Eigen::Vector2d& target_left, const Eigen::Vector2d& target_right,
                                  const Eigen::Vector2d& hand_left, const Eigen::Vector2d& hand_right);

}  // namespace eyehand::protocols
