// The first paper's experiments end to end on one rig: stage-1 and stage-2 data collection,
// the hyper-parameter sweep on training data, histogram-equalised and uniform networks
// trained on the same samples, their evaluation, and merged closed-loop reaching.
#pragma once

#include "learner/hebbian_network.h"
#include "learner/hebbian_sweep.h"
#include "tools/protocols/hand_eye_protocols.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

namespace eyehand::protocols {

struct HebbianExperimentConfig {
  HandEyeConfig hand_eye;
  Stage1Protocol stage1;
  Stage2Protocol stage2;
  // The reaching protocol, with the paper's whole step (stage2_gain 1); its seed is the run
  // seed the test targets are derived from (reach_test_protocol).
  ReachProtocol reach;
  // Ours beside it: reaching again with a damped stage-2 step, the gain chosen from these
  // candidates by reaching `reach_gain_trials` targets of a validation draw
  // (reach_validation_protocol: never a test target), by best_reach_gain's rule. Empty: no
  // damped run.
  std::vector<double> reach_gains{1.0, 0.75, 0.5, 0.35, 0.25};
  // Stage 2 tested as the paper does: this many random origins, 200 frames each. 0: not run.
  int stage2_paper_origins = 5;
  // Ours beside the paper's stage 2: a network that also sees the arm's posture at the
  // origin, (dy, dx_left, dx_right, joint0, joint1) -> joint changes, with this many neurons
  // along each posture dimension (N along the pixel differences); histogram-equalised, the
  // same sweep, samples and test. 0: not trained. 2: the lowest cross-validated sweep score on
  // the training samples among 2 and 3, on 9 of 10 seeds (docs/experiments.md, "Reproducing the papers").
  // That choice reads training samples only: the sweep's folds split result.stage2.train
  // (train_allocation passes nothing else to sweep_hebbian), and neither the test set nor
  // the paper-protocol origins enter it; its score is the sweep's, not a test RMSE.
  int stage2_conditioned_neurons = 2;
  // HE against uniform: a paired bootstrap of the RMSE difference on each stage's test
  // samples (stage 2: whole origins resampled), this many resamples from this seed.
  int bootstrap_resamples = 2000;
  std::uint64_t bootstrap_seed = 1;
  int reach_gain_trials = 10;
  learner::HebbianConfig network;  // base for both stages; sigma/eta/C from the sweep when on
  bool sweep = true;
  learner::SweepOptions sweep_options;
  bool progress = true;  // progress bars (drawn only on a terminal)

  // The paper's sizes: 7,000 stage-1 updates, 45 x 100 stage-2 updates, 100 reaching tests.
  // The joints, home and ranges are the rig's roles' (with_roles, HandEyeLoop).
  static HebbianExperimentConfig full();
  // A few minutes: for the demo and for checks.
  static HebbianExperimentConfig quick();
  void validate() const;
};

// One stage's outcome for one neuron allocation.
struct AllocationResult {
  std::optional<learner::HebbianNetwork> network;
  learner::SweepResult sweep;
  Eigen::MatrixXd predicted;        // on the test samples, raw units
  Eigen::VectorXd rmse;             // per joint, rad
  Eigen::VectorXd wrong_direction;  // per joint, fraction (stage 2)
  // The same two scores on the network's own training samples (stage 2): the paper
  // defines its wrong-direction ratio "over total number of training set".
  Eigen::VectorXd train_rmse, train_wrong_direction;
  Eigen::MatrixXd train_predicted;  // on the training samples, raw units (stage 2)
};

struct StageResult {
  SampleSet train, test;
  AllocationResult he, uniform;
};

// Stage 2 evaluated one origin at a time, as the paper tests it ("after moving the arm
// randomly to one location"): per origin of a test set, the HE network's errors there.
struct Stage2OriginResult {
  int origin = 0;
  Eigen::Vector2d joints{0, 0};  // the origin posture (rad)
  int samples = 0;
  Eigen::Vector2d rmse{0, 0};             // rad, per joint
  Eigen::Vector2d wrong_direction{0, 0};  // fraction, per joint
};
// Splits `test` by origin (group) and scores `predicted` (rows of `test`) on each.
std::vector<Stage2OriginResult> per_origin(const SampleSet& test, const Eigen::MatrixXd& predicted, double threshold);

// One candidate of the damped-step choice, measured on the training-side targets.
struct ReachGainTrial {
  double gain = 1.0;
  int successes = 0;
  double mean_final_px = 0.0;  // mean over trials of the final |pixel differences| (px)
};

struct HebbianExperimentResult {
  StageResult stage1, stage2;
  // Stage 1 trained on the paper's reading (the head as read while it tracks, lagging;
  // the same ticks as stage1.train) and tested on stage1.test: HE, with the sweep.
  SampleSet stage1_as_read;
  AllocationResult stage1_as_read_he;
  std::vector<Stage2OriginResult> stage2_origins;  // HE, the all-range test set's origins
  AllocationResult stage2_conditioned_he;          // ours: stage 2 seeing the origin's arm posture
  // The paper's protocol: a few random origins with 200 frames each (its own test draw), HE.
  SampleSet stage2_paper_test;
  std::vector<Stage2OriginResult> stage2_paper_origins;
  std::vector<ReachTrial> reach;          // the paper's whole step, test targets
  std::vector<ReachGainTrial> reach_gains;  // the choice of the damped step
  double reach_gain = 1.0;                // the gain chosen
  std::vector<ReachTrial> reach_damped;   // that gain, the same test targets
  long control_ticks = 0;
  long region_frames = 0, whole_rereads = 0;  // HandEyeLoop's regions of interest
  double wall_s = 0.0;
  std::vector<std::pair<std::string, double>> phase_s;  // wall time of each phase, in order
  long peak_rss_kb = 0;
  nlohmann::json metrics;  // what metrics.json holds
};

// `config` with the ranges of the rig's roles: stage 1's motion, stage 2's origins and the
// reaching targets (ExperimentRoles::stage1, stage2). Throws as validate().
HebbianExperimentConfig with_roles(HebbianExperimentConfig config, const RigRoles& roles);

// Motor scalers: stage 1 maps the joint range of its motion, stage 2 the +-max_offset range.
learner::LinearScaler stage1_motor_range(const HebbianExperimentConfig& config);
learner::LinearScaler stage2_motor_range(const HebbianExperimentConfig& config);
// Every test set of a run is a test draw of its run seed (draws.h), each its own stream:
// stage 2 is tested at other origins than it was trained at, a quarter as many (at least 3),
// from test_seed(stage2.seed, TestDraw::stage2).
Stage2Protocol stage2_test_protocol(const HebbianExperimentConfig& config);
// The paper's stage-2 test: stage2_paper_origins origins of 200 frames, from
// test_seed(stage2.seed, TestDraw::stage2_paper).
Stage2Protocol stage2_paper_test_protocol(const HebbianExperimentConfig& config);
// The reaching test targets: `reach` with its seed replaced by test_seed(seed, reach_targets).
ReachProtocol reach_test_protocol(const ReachProtocol& reach);
// The damped step's selection targets: `reach` with `trials` targets from validation_seed(seed, 0).
ReachProtocol reach_validation_protocol(const ReachProtocol& reach, int trials);

// Measures the damped step's candidate gains: reaches every target of `protocol` (its seed is
// the draw: reach_validation_protocol) with each gain. Throws std::invalid_argument naming
// "reaching-gain selection" when protocol.seed is not a validation draw (before the rig
// moves), and for no candidates.
std::vector<ReachGainTrial> measure_reach_gains(HandEyeLoop& loop, const learner::HebbianNetwork& stage1,
                                                const learner::HebbianNetwork& stage2, const ReachProtocol& protocol,
                                                const std::vector<double>& gains);
// Within this of the smallest mean final pixel difference (px), gains count as tied: below a
// pixel, ten targets' means differ by the detector's noise, not by the step.
inline constexpr double kReachGainTiePx = 1.0;
// The rule: the most successes; among those, every gain whose mean final pixel difference is
// within kReachGainTiePx of the smallest is tied, and the tie goes to the largest gain, the
// step nearest the paper's whole step (1.0 when it is tied). A gain whose trials all lost the
// hand scores infinity.
double best_reach_gain(const std::vector<ReachGainTrial>& measured);

// Runs everything on an active rig and writes, under `out`: the samples (CSV, raw and
// normalised), the trained networks, figures/*.png, metrics.json and report.md.
HebbianExperimentResult run_hebbian_experiment(rig::Rig& rig, const HebbianExperimentConfig& config,
                                               const std::filesystem::path& out,
                                               const std::string& rig_label);

// Trains one network on a stage's training samples with the given sensory allocation,
// sweeping sigma, eta and C on the training samples first when `sweep` is on.
AllocationResult train_allocation(const SampleSet& train, learner::HebbianConfig config,
                                  learner::Allocation allocation, bool sweep,
                                  const learner::SweepOptions& sweep_options,
                                  const learner::LinearScaler& motor_range);
// Fills `result`'s predictions, RMSE and wrong-direction ratio on `test`.
void evaluate_allocation(AllocationResult& result, const SampleSet& test, double wrong_direction_threshold);
// Fills `result`'s train_rmse and train_wrong_direction on `train`, the samples it was
// trained on.
void evaluate_on_training(AllocationResult& result, const SampleSet& train, double wrong_direction_threshold);

// Stage 2's samples with the arm's posture at each sample's origin (samples.origins[group])
// appended to the sensory signal: what the robot knows of its arm when it plans a step.
SampleSet with_origin_posture(const SampleSet& stage2_samples);

// The first paper's wrong-direction threshold: an actual change above 0.5 deg.
inline constexpr double kWrongDirectionThresholdRad = 0.5 * M_PI / 180.0;

// Trains the HE and uniform networks of one stage on its samples and evaluates them on the
// stage's test samples (sweep first when asked). `motor_range` fixes the motor scaler.
void fit_and_evaluate(StageResult& stage, const learner::HebbianConfig& base, bool sweep,
                      const learner::SweepOptions& sweep_options, const learner::LinearScaler& motor_range,
                      double wrong_direction_threshold);

}  // namespace eyehand::protocols
