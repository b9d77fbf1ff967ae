// Static reservoir computing (attractor-based computation, Emmerich, Reinhart & Steil 2010),
// as in the pointing paper: a fixed random recurrent layer driven by a clamped input until
// its state settles, y(k) = f(W_inp u + W_res y(k-1)), read out by ridge regression.
#pragma once

#include "learner/linear_scaler.h"
#include "learner/regressor.h"
#include "learner/ridge_regression.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace eyehand::learner {

enum class ReservoirActivation { logistic, tanh };

struct StaticReservoirConfig {
  int neurons = 50;
  // W_res: this fraction of each row non-zero, uniform in [-weight_range, weight_range],
  // then scaled to the given spectral radius (largest |eigenvalue|).
  double reservoir_density = 0.2;
  double reservoir_weight_range = 1.0;
  double spectral_radius = 0.99;
  // W_inp as in the ELM: uniform in [-range, range], this fraction non-zero per neuron.
  double input_weight_range = 0.5;
  double input_weight_density = 0.5;
  // The paper's f is not named for the reservoir; its ELM uses the logistic, so do we.
  ReservoirActivation activation = ReservoirActivation::logistic;
  // Each input column is mapped from its training range to [input_lo, input_hi] (paper: [0.1, 0.9]).
  double input_lo = 0.1;
  double input_hi = 0.9;
  // Settling: iterate from y(0) = 0 until ||y(k) - y(k-1)||_2 < convergence_tolerance or
  // max_iterations updates have been made (reported in SettleStats, not an error).
  double convergence_tolerance = 1e-10;
  int max_iterations = 1000;
  // Read-out on the settled states, with an unpenalised bias column.
  RidgeConfig readout{1e-6, true};
  std::uint64_t seed = 1;
  // Throws std::invalid_argument naming the bad field and value.
  void validate() const;
};

// How settling went over a batch of inputs.
struct SettleStats {
  int samples = 0;
  int not_converged = 0;        // samples that hit max_iterations
  int max_iterations_used = 0;  // largest number of updates any sample needed
  double mean_iterations = 0;
  double max_last_update = 0;   // largest final ||y(k) - y(k-1)||_2 over the batch
};

class StaticReservoir final : public Regressor {
 public:
  // Throws std::invalid_argument if config.validate() does.
  explicit StaticReservoir(StaticReservoirConfig config = {});
  // Inputs N x p (pixel coordinates or 3-D coordinates), targets N x q in their own units.
  // Throws as Regressor::fit, and std::runtime_error if the drawn W_res has spectral
  // radius zero (cannot be scaled).
  void fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) override;
  Eigen::MatrixXd predict(const Eigen::MatrixXd& inputs) const override;
  std::string name() const override { return "src"; }
  bool fitted() const override { return fitted_; }

  // Settled states (M x neurons) for raw inputs; fills stats if given. Throws as predict().
  Eigen::MatrixXd settled_states(const Eigen::MatrixXd& inputs, SettleStats* stats = nullptr) const;
  // Prediction plus how settling went.
  Eigen::MatrixXd predict(const Eigen::MatrixXd& inputs, SettleStats& stats) const;
  // Settling statistics of the training set, from the last fit().
  const SettleStats& training_settle_stats() const { return training_stats_; }
  // Spectral radius of W_res, recomputed with Eigen::EigenSolver.
  double measured_spectral_radius() const;

  const StaticReservoirConfig& config() const { return config_; }
  const Eigen::MatrixXd& input_weights() const { return input_weights_; }          // neurons x p
  const Eigen::MatrixXd& reservoir_weights() const { return reservoir_weights_; }  // neurons x neurons
  const LinearScaler& input_scaler() const { return input_scaler_; }
  const LinearReadout& readout() const { return readout_; }

 private:
  StaticReservoirConfig config_;
  LinearScaler input_scaler_;
  Eigen::MatrixXd input_weights_, reservoir_weights_;
  LinearReadout readout_;
  SettleStats training_stats_;
  bool fitted_ = false;
};

// Largest |eigenvalue| of a square matrix (dense EigenSolver). Throws std::invalid_argument
// if the matrix is not square or empty, std::runtime_error if the solver fails.
double spectral_radius(const Eigen::MatrixXd& m);

}  // namespace eyehand::learner
