// When does histogram equalisation help? An offline study over stage-1 samples collected by
// `eyehand reproduce`: the HE and uniform stage-1 networks trained with the experiment's
// sweep and selection rule (hebbian_experiment.h, train_allocation) under conditions that
// change one factor at a time (a skewed training distribution, the neuron count, sensing
// noise, the rig), each scored on the test samples as collected, with a paired bootstrap
// interval for HE - uniform.
#pragma once

#include "learner/hebbian_network.h"
#include "learner/hebbian_sweep.h"
#include "tools/protocols/hebbian_samples.h"
#include "tools/protocols/metrics.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::protocols {

// The PTU-D46's position resolution: 185.1428 arc-seconds.
inline constexpr double kPtuD46StepRad = 185.1428 / 3600.0 * M_PI / 180.0;

// One folder written by `eyehand reproduce`: its stage-1 samples.
struct StudySamples {
  std::string label;  // the folder's name
  SampleSet train, test;
  std::optional<SampleSet> train_as_read;  // stage1/train_as_read_raw.csv, when written
};

// Reads DIR/stage1/train_raw.csv and test_raw.csv (and train_as_read_raw.csv when present).
// Throws std::runtime_error naming the folder when it is missing, or the file when one is
// missing or malformed (read_samples_csv), or when the as-read file's length differs.
StudySamples load_study_samples(const std::filesystem::path& dir);

// The skew family: sample i's weight is exp(k * z_i), z_i = (x_i - min x) / (max x - min x)
// of column `column` over the set (so k = 0 is flat and the densest end is exp(k) times the
// sparsest). Normalised to sum to 1. Throws std::invalid_argument for a bad column, an empty
// set, or a column with no spread.
std::vector<double> skew_weights(const SampleSet& samples, int column, double k);
// The same weights exp(k z) for the rows of `target`, z over `reference`'s range of the column
// (so a test set can be weighted as the training set was skewed); not normalised, z may
// leave [0, 1]. Throws as skew_weights (for `reference`).
std::vector<double> skew_weights_for(const SampleSet& reference, const SampleSet& target, int column, double k);
// Draws `n` samples with replacement with those weights (from `seed`) and keeps them in
// their original order (the sweep's folds are contiguous runs of the trajectory, and the
// network learns online in this order). Throws as skew_weights, and for n < 1.
SampleSet skew_resample(const SampleSet& samples, int column, double k, int n, std::uint64_t seed);

// Rounds the given sensory columns to the nearest multiple of `step` (raw units): what a
// reading of that resolution gives. Throws std::invalid_argument for a bad column or a step
// that is not positive and finite.
SampleSet quantise(const SampleSet& samples, const std::vector<int>& columns, double step);

struct HeStudyConfig {
  learner::HebbianConfig network;  // base of both networks (N = neurons_per_dim)
  learner::SweepOptions sweep_options;  // the experiment's grid (hebbian_sweep.h)
  bool sweep = true;
  int bootstrap_resamples = 2000;
  std::uint64_t seed = 1;
  // The factors, applied to the first samples folder.
  int skew_column = 0;                       // pan
  std::vector<double> skews{-4, -2, 0, 1, 2, 4, 6};  // k of skew_weights; the resampled set is as large as the original
  std::vector<int> neurons{5, 7, 10, 14, 20};  // N; the sigma grid is scaled by 10 / N (constant in neuron spacings)
  std::vector<int> quantisation_multiples{1, 8, 16, 32, 64};  // of kPtuD46StepRad, on pan and tilt, training and test
  bool as_read = true;  // train on the head as read (lagging) when the folder has it
  bool progress = true;

  static HeStudyConfig full();
  static HeStudyConfig quick();  // the experiment's quick grid, fewer levels and resamples
  void validate() const;
};

// One condition: both allocations trained on `train`, scored on `test`.
struct HeStudyCondition {
  std::string factor;  // "rig", "skew", "neurons", "lag", "quantisation"
  std::string samples;  // the folder's label
  std::string level;    // human-readable level, e.g. "k = 2"
  double x = 0;         // the level as a number (for figures): k, N, step (deg), folder index
  int train_samples = 0, test_samples = 0;
  Eigen::VectorXd he_rmse, uniform_rmse;  // per joint, rad
  PairedDifference difference;             // HE - uniform, rad
  learner::HebbianConfig he_params, uniform_params;  // the sweep's choices
  // With test weights (skew): the same three scores with the test poses weighted, i.e. for
  // test poses distributed as the training set (importance weighting).
  bool weighted = false;
  Eigen::VectorXd he_rmse_weighted, uniform_rmse_weighted;
  PairedDifference difference_weighted;
};

struct HeStudyResult {
  std::vector<HeStudyCondition> conditions;
  double wall_s = 0;
  nlohmann::json metrics;
};

// Trains HE and uniform on `train` (sweep on `train` only), scores both on `test` and
// bootstraps the difference over test samples from `bootstrap_seed`; with `test_weights`
// (one a test row) also the weighted scores.
HeStudyCondition run_he_condition(const SampleSet& train, const SampleSet& test, const learner::HebbianConfig& network,
                                  bool sweep, const learner::SweepOptions& sweep_options, int bootstrap_resamples,
                                  std::uint64_t bootstrap_seed, const std::vector<double>& test_weights = {});

// Every condition: each folder as collected (factor "rig"), then skew, neurons, lag and
// quantisation on the first folder. Progress bars on a terminal when config.progress.
HeStudyResult run_he_study(const std::vector<StudySamples>& folders, const HeStudyConfig& config);

nlohmann::json he_study_metrics(const HeStudyResult& result, const HeStudyConfig& config);

// Writes report.md, metrics.json and figures/he_minus_uniform.png under `out`.
void write_he_study_outputs(const HeStudyResult& result, const HeStudyConfig& config, const std::filesystem::path& out);

}  // namespace eyehand::protocols
