// Extreme learning machine (Huang et al. 2006) with batch intrinsic plasticity, as in the
// pointing paper: fixed random sparse input weights, logistic hidden neurons whose slope and
// bias are set by batch IP, and a ridge-regression read-out.
#pragma once

#include "learner/intrinsic_plasticity.h"
#include "learner/linear_scaler.h"
#include "learner/regressor.h"
#include "learner/ridge_regression.h"

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <string>

namespace eyehand::learner {

// rows x cols weights uniform in [-half_range, half_range]; in each row exactly
// max(1, round(row_density * cols)) entries are non-zero (positions drawn at random), so no
// neuron is left without input. Draws from rng: positions then values, row by row.
// Throws std::invalid_argument on non-positive sizes, half_range <= 0 or density outside (0, 1].
Eigen::MatrixXd random_sparse_weights(int rows, int cols, double half_range, double row_density,
                                      std::mt19937_64& rng);

struct ElmConfig {
  int hidden_neurons = 30;
  // Input weights uniform in [-input_weight_range, input_weight_range] (the paper says
  // "normal distribution between [-0.5, 0.5]"; we read it as uniform), with this fraction
  // non-zero per hidden neuron.
  double input_weight_range = 0.5;
  double input_weight_density = 0.5;
  // Batch intrinsic plasticity on the hidden layer; off gives a plain ELM logistic(W u).
  bool intrinsic_plasticity = true;
  IntrinsicPlasticityConfig ip;
  // Read-out ridge regression on the hidden activations, with an unpenalised bias column.
  RidgeConfig readout{0.01, true};
  // Each input column is mapped linearly from its training range to [input_lo, input_hi].
  // The paper does not say how the ELM's inputs were scaled; [-1, 1] is our choice.
  double input_lo = -1.0;
  double input_hi = 1.0;
  std::uint64_t seed = 1;
  // Throws std::invalid_argument naming the bad field and value.
  void validate() const;
};

class Elm final : public Regressor {
 public:
  // Throws std::invalid_argument if config.validate() does.
  explicit Elm(ElmConfig config = {});
  // Inputs N x p (e.g. pixel coordinates), targets N x q in their own units (radians for
  // joints). Needs N >= 2. See Regressor::fit for the errors.
  void fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) override;
  Eigen::MatrixXd predict(const Eigen::MatrixXd& inputs) const override;
  std::string name() const override { return "elm"; }
  bool fitted() const override { return fitted_; }

  // Hidden activations (M x hidden) for raw inputs, after IP. Throws as predict().
  Eigen::MatrixXd hidden_activations(const Eigen::MatrixXd& inputs) const;
  // Hidden summed inputs x = W_inp u (M x hidden) for raw inputs, before slope and bias.
  Eigen::MatrixXd synaptic_sums(const Eigen::MatrixXd& inputs) const;
  const ElmConfig& config() const { return config_; }
  const Eigen::MatrixXd& input_weights() const { return input_weights_; }  // hidden x p
  const NeuronGains& gains() const { return gains_; }
  const LinearScaler& input_scaler() const { return input_scaler_; }
  const LinearReadout& readout() const { return readout_; }

 private:
  ElmConfig config_;
  LinearScaler input_scaler_;
  Eigen::MatrixXd input_weights_;
  NeuronGains gains_;
  LinearReadout readout_;
  bool fitted_ = false;
};

}  // namespace eyehand::learner
