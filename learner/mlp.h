// Multi-layer perceptron as in the pointing paper: one tanh hidden layer (3 neurons), linear
// outputs, trained by batch back-propagation (full-batch gradient descent on the summed
// squared error), inputs scaled to [-0.9, 0.9], targets in their own units (radians).
#pragma once

#include "learner/linear_scaler.h"
#include "learner/regressor.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace eyehand::learner {

// Which batch gradient a step follows. batch_mean: of E = 1/(2N) sum_samples sum_outputs
// (v - y)^2 (the per-sample updates averaged). batch_sum: of N times that (the per-sample
// updates summed); with N = 391 and the paper's rate 0.005 that step exceeds the stability
// bound 2 / lambda_max (lambda_max >= N from the output bias alone) and training diverges.
enum class MlpGradient { batch_mean, batch_sum };

struct MlpConfig {
  int hidden_neurons = 3;
  double learning_rate = 0.005;
  MlpGradient gradient = MlpGradient::batch_mean;
  // Training stops at max_epochs, or earlier once the training error has stabilised:
  // E(t - stop_window) - E(t) < stop_relative_decrease * E(t - stop_window), i.e. less
  // than 0.1 % improvement over the last 100 epochs by default. At the paper's rate this
  // takes some 2e4 epochs on a 391-sample set, not the paper's 222.
  int max_epochs = 50000;
  int stop_window = 100;
  double stop_relative_decrease = 1e-3;
  // Each input column is mapped from its training range to [input_lo, input_hi].
  double input_lo = -0.9;
  double input_hi = 0.9;
  // Initial weights and biases uniform in [-init_range, init_range].
  double init_range = 0.5;
  std::uint64_t seed = 1;
  // Throws std::invalid_argument naming the bad field and value.
  void validate() const;
};

// What training did.
struct MlpTrainingSummary {
  int epochs = 0;                    // gradient steps taken
  int best_epoch = 0;                // epoch whose weights were kept (lowest training error)
  double training_mse = 0;           // mean squared error per output entry at best_epoch
  bool stabilised = false;           // the stopping rule fired before max_epochs
  bool diverged = false;             // the error became non-finite or grew 1e6-fold; best weights kept
  std::vector<double> mse_per_epoch; // before each step (entry 0 = initial weights)
};

class Mlp final : public Regressor {
 public:
  // Throws std::invalid_argument if config.validate() does.
  explicit Mlp(MlpConfig config = {});
  // Inputs N x p, targets N x q (radians for joints; not rescaled). See Regressor::fit.
  void fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) override;
  Eigen::MatrixXd predict(const Eigen::MatrixXd& inputs) const override;
  std::string name() const override { return "mlp"; }
  bool fitted() const override { return fitted_; }

  const MlpTrainingSummary& training_summary() const { return summary_; }
  const MlpConfig& config() const { return config_; }
  const LinearScaler& input_scaler() const { return input_scaler_; }
  const Eigen::MatrixXd& hidden_weights() const { return w1_; }   // hidden x p
  const Eigen::VectorXd& hidden_bias() const { return b1_; }      // hidden
  const Eigen::MatrixXd& output_weights() const { return w2_; }   // q x hidden
  const Eigen::VectorXd& output_bias() const { return b2_; }      // q

 private:
  Eigen::MatrixXd forward(const Eigen::MatrixXd& scaled_inputs, Eigen::MatrixXd* hidden) const;

  MlpConfig config_;
  LinearScaler input_scaler_;
  Eigen::MatrixXd w1_, w2_;
  Eigen::VectorXd b1_, b2_;
  MlpTrainingSummary summary_;
  bool fitted_ = false;
};

}  // namespace eyehand::learner
