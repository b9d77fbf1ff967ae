// Training a learner several times from different seeds and keeping the best on the
// training set, as the pointing paper does (50 restarts), with the spread over restarts.
#pragma once

#include "learner/regressor.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace eyehand::learner {

struct RestartConfig {
  int restarts = 50;
  // Restart i trains with seed restart_seed(base_seed, i).
  std::uint64_t base_seed = 1;
  // Throws std::invalid_argument naming the field ("restarts") if < 1.
  void validate() const;
};

// Seed of restart `index` (>= 0): a SplitMix64 hash of base_seed and index, so that
// neighbouring base seeds give unrelated sequences.
std::uint64_t restart_seed(std::uint64_t base_seed, int index);

// Builds an untrained learner with the given seed.
using RegressorFactory = std::function<std::unique_ptr<Regressor>(std::uint64_t seed)>;
// Training-set score of a fitted learner, lower is better (for example the hand position
// error through the arm's kinematics). Default: rms_error of predict(inputs) against targets.
using TrainingScore =
    std::function<double(const Regressor& model, const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets)>;
// Called after each restart is trained and scored, e.g. to compute its test error.
using RestartObserver = std::function<void(int index, std::uint64_t seed, const Regressor& model, double score)>;

// A factory for any learner whose config has a `seed` field: copies config, sets the seed.
template <class Model, class Config>
RegressorFactory factory_for(const Config& config) {
  return [config](std::uint64_t seed) -> std::unique_ptr<Regressor> {
    Config c = config;
    c.seed = seed;
    return std::make_unique<Model>(c);
  };
}

struct RestartSummary {
  std::vector<std::uint64_t> seeds;   // per restart
  std::vector<double> training_scores;  // per restart; a non-finite score counts as +infinity
  int best_index = 0;                  // first restart with the lowest score
  double mean = 0, variance = 0, min = 0, max = 0;  // over the finite scores; variance with
                                                    // 1/(K-1) (0 for K = 1)
  int non_finite = 0;                  // restarts whose score was not finite
};

struct RestartResult {
  std::unique_ptr<Regressor> best;
  RestartSummary summary;
};

// Trains config.restarts learners on (inputs, targets), scores each with `score`, keeps the
// best. Throws std::invalid_argument on a bad config or empty factory, std::runtime_error
// if no restart has a finite score; exceptions from fit() propagate.
RestartResult train_with_restarts(const RegressorFactory& factory, const Eigen::MatrixXd& inputs,
                                  const Eigen::MatrixXd& targets, const RestartConfig& config,
                                  const TrainingScore& score = {}, const RestartObserver& observer = {});

}  // namespace eyehand::learner
