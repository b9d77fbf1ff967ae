#include "learner/static_reservoir.h"

#include "learner/config_check.h"
#include "learner/elm.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace eyehand::learner {

double spectral_radius(const Eigen::MatrixXd& m) {
  if (m.rows() == 0 || m.rows() != m.cols())
    throw std::invalid_argument("spectral_radius: matrix must be square and non-empty");
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(m, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) throw std::runtime_error("spectral_radius: eigenvalue solver failed");
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

void StaticReservoirConfig::validate() const {
  const ConfigCheck check("StaticReservoirConfig");
  check.at_least("neurons", neurons, 1);
  check.fraction("reservoir_density", reservoir_density);
  check.positive("reservoir_weight_range", reservoir_weight_range);
  check.non_negative("spectral_radius", spectral_radius);
  check.positive("input_weight_range", input_weight_range);
  check.fraction("input_weight_density", input_weight_density);
  check.input_range(input_lo, input_hi);
  check.positive("convergence_tolerance", convergence_tolerance);
  check.at_least("max_iterations", max_iterations, 1);
  check.nested("readout", readout);
}

StaticReservoir::StaticReservoir(StaticReservoirConfig config) : config_(config) { config_.validate(); }

void StaticReservoir::fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) {
  check_training_data(inputs, targets, "StaticReservoir::fit");
  fitted_ = false;
  std::mt19937_64 rng(config_.seed);
  input_scaler_ = LinearScaler::fit(inputs, config_.input_lo, config_.input_hi);
  input_weights_ = random_sparse_weights(config_.neurons, static_cast<int>(inputs.cols()),
                                         config_.input_weight_range, config_.input_weight_density, rng);
  reservoir_weights_ = random_sparse_weights(config_.neurons, config_.neurons, config_.reservoir_weight_range,
                                             config_.reservoir_density, rng);
  const double radius = spectral_radius(reservoir_weights_);
  if (!(radius > 0))
    throw std::runtime_error("StaticReservoir::fit: drawn reservoir has spectral radius 0 (seed " +
                             std::to_string(config_.seed) + "); use a higher reservoir_density");
  reservoir_weights_ *= config_.spectral_radius / radius;
  fitted_ = true;  // settled_states() needs the weights
  const Eigen::MatrixXd states = settled_states(inputs, &training_stats_);
  fitted_ = false;
  readout_ = fit_ridge(states, targets, config_.readout);
  fitted_ = true;
}

Eigen::MatrixXd StaticReservoir::settled_states(const Eigen::MatrixXd& inputs, SettleStats* stats) const {
  check_prediction_inputs(inputs, input_weights_.cols(), fitted_, "StaticReservoir");
  const Eigen::MatrixXd drive = input_scaler_.transform_rows(inputs) * input_weights_.transpose();
  const int n = config_.neurons;
  Eigen::MatrixXd states(inputs.rows(), n);
  SettleStats s;
  s.samples = static_cast<int>(inputs.rows());
  double iteration_sum = 0;
  Eigen::VectorXd y(n), next(n);
  for (Eigen::Index k = 0; k < inputs.rows(); ++k) {
    const Eigen::VectorXd u = drive.row(k).transpose();
    y.setZero();
    double update = 0;
    int it = 0;
    while (it < config_.max_iterations) {
      next = u + reservoir_weights_ * y;
      if (config_.activation == ReservoirActivation::logistic)
        next = (1.0 + (-next.array()).exp()).inverse().matrix();
      else
        next = next.array().tanh().matrix();
      update = (next - y).norm();
      y.swap(next);
      ++it;
      if (update < config_.convergence_tolerance) break;
    }
    if (!(update < config_.convergence_tolerance)) ++s.not_converged;
    s.max_iterations_used = std::max(s.max_iterations_used, it);
    s.max_last_update = std::max(s.max_last_update, update);
    iteration_sum += it;
    states.row(k) = y.transpose();
  }
  s.mean_iterations = s.samples > 0 ? iteration_sum / s.samples : 0.0;
  if (stats) *stats = s;
  return states;
}

Eigen::MatrixXd StaticReservoir::predict(const Eigen::MatrixXd& inputs) const {
  return readout_.apply(settled_states(inputs));
}

Eigen::MatrixXd StaticReservoir::predict(const Eigen::MatrixXd& inputs, SettleStats& stats) const {
  return readout_.apply(settled_states(inputs, &stats));
}

double StaticReservoir::measured_spectral_radius() const {
  if (!fitted_) throw std::logic_error("StaticReservoir::measured_spectral_radius before fit()");
  return spectral_radius(reservoir_weights_);
}

}  // namespace eyehand::learner
