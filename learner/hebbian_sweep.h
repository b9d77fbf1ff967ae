// Choosing sigma, eta and C (which the paper does not give) from the training data only:
// k-fold cross-validation over a grid, inside the training set, never touching test data.
#pragma once

#include "learner/hebbian_network.h"
#include "learner/linear_scaler.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace eyehand::learner {

// The grid, in the config's units (sigma normalised, eta and C dimensionless). The defaults span
// sigma from a fifth of the uniform neuron spacing (1/N = 0.1) to three quarters of it, eta over a
// decade and a half, and C from "just dominant" (the sensory term W pv is ~1e-2) to large.
struct SweepGrid {
  std::vector<double> sigma{0.02, 0.035, 0.05, 0.075};
  std::vector<double> eta{0.003, 0.01, 0.03, 0.1};
  std::vector<double> training_weight{1.0, 10.0, 100.0};
};

struct SweepOptions {
  SweepGrid grid;
  // The training sequence is cut into contiguous blocks (consecutive samples of a trajectory
  // are nearly the same, so holding out single samples would be optimistic); blocks are
  // assigned to `folds` folds at random from `seed`. Each fold's network is trained on the
  // other folds' samples in their original order (scalers and centres refitted on them).
  int folds = 3;
  int block_length = 100;
  std::uint64_t seed = 1;
  // Grid points are trained on this many threads (0: eyehand::thread_budget(), the
  // hardware threads or EYEHAND_THREADS). The result is the same for any number.
  int threads = 0;
  void validate() const;  // throws std::invalid_argument naming the bad field
};

struct SweepRow {
  double sigma = 0, eta = 0, training_weight = 0;
  std::vector<double> rmse_raw;         // per motor output, raw units (e.g. rad), over all folds
  std::vector<double> rmse_normalised;  // the same divided by the training range of each output
  double score = 0;                     // mean of rmse_normalised: what the sweep minimises
};

struct SweepResult {
  std::vector<SweepRow> rows;  // sigma-major, then eta, then C
  std::size_t best = 0;        // index of the lowest score (first on ties)
  HebbianConfig best_config;   // base config with the best sigma, eta, C
};

// Runs the grid (rows * folds trainings) with `base` for every other field. motor_scaler as in
// NetworkShape::fit. progress(done, total) is called after each training if given (from
// the sweep's threads, one call at a time, `done` counting up). Throws
// std::invalid_argument on a bad config or options, or fewer than 2 blocks per fold.
SweepResult sweep_hebbian(const HebbianConfig& base, const Eigen::MatrixXd& sensory_raw,
                          const Eigen::MatrixXd& motor_raw, const SweepOptions& options = {},
                          const std::optional<LinearScaler>& motor_scaler = std::nullopt,
                          const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace eyehand::learner
