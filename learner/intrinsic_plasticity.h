// Batch intrinsic plasticity (Neumann & Steil, ICANN 2011): per hidden neuron, a slope a_i
// and bias b_i such that logistic(a_i x + b_i) over the training set follows an exponential
// distribution of mean mu, which spreads the neurons over informative working ranges.
#pragma once

#include <Eigen/Core>

#include <random>

namespace eyehand::learner {

struct IntrinsicPlasticityConfig {
  // Mean mu of the exponential target distribution of each neuron's output, in (0, 0.5).
  double target_mean = 0.2;
  // Ridge weight on (a_i, b_i) in the 2x2 least-squares fit (the paper leaves it open; it
  // only guards neurons whose input barely varies).
  double ridge_alpha = 1e-4;
  // The logistic's logit is finite only on (0, 1): targets are drawn from the exponential
  // truncated to [0, 1) (inverse CDF), then clamped to [clip, 1 - clip].
  double clip = 1e-6;
  // Throws std::invalid_argument naming the field if out of range.
  void validate() const;
};

// Per-neuron slopes and biases: activation_i = logistic(slope[i] * x_i + bias[i]).
struct NeuronGains {
  Eigen::VectorXd slope;
  Eigen::VectorXd bias;
  // synaptic_sums: N x H -> N x H activations in (0, 1).
  Eigen::MatrixXd activate(const Eigen::MatrixXd& synaptic_sums) const;
};

// Element-wise logistic 1 / (1 + exp(-x)).
Eigen::MatrixXd logistic(const Eigen::MatrixXd& x);

// Fits one (a_i, b_i) per column of synaptic_sums (N x H, N >= 2: the summed input x_i of
// neuron i for each training sample): sorts x_i, draws N targets from the truncated
// exponential, sorts them, and solves argmin ||a x_i + b - logit(t)||^2 + alpha ||(a,b)||^2.
// Draws N*H numbers from rng, neuron by neuron. Throws std::invalid_argument on a bad
// config, fewer than 2 rows or non-finite sums.
NeuronGains fit_batch_intrinsic_plasticity(const Eigen::MatrixXd& synaptic_sums,
                                           const IntrinsicPlasticityConfig& config, std::mt19937_64& rng);

}  // namespace eyehand::learner
