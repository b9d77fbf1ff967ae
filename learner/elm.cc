#include "learner/elm.h"

#include "learner/config_check.h"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::learner {

Eigen::MatrixXd random_sparse_weights(int rows, int cols, double half_range, double row_density,
                                      std::mt19937_64& rng) {
  if (rows <= 0 || cols <= 0)
    throw std::invalid_argument("random_sparse_weights: sizes must be positive, got " + std::to_string(rows) +
                                " x " + std::to_string(cols));
  if (!(half_range > 0 && std::isfinite(half_range)))
    throw std::invalid_argument("random_sparse_weights: half_range must be > 0, got " + std::to_string(half_range));
  if (!(row_density > 0 && row_density <= 1))
    throw std::invalid_argument("random_sparse_weights: row_density must be in (0, 1], got " +
                                std::to_string(row_density));
  const int per_row = std::max(1, static_cast<int>(std::lround(row_density * cols)));
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(rows, cols);
  std::vector<int> columns(static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    std::iota(columns.begin(), columns.end(), 0);
    portable_shuffle(columns, rng);
    for (int k = 0; k < per_row; ++k)
      w(r, columns[static_cast<std::size_t>(k)]) = uniform_between(rng, -half_range, half_range);
  }
  return w;
}

void ElmConfig::validate() const {
  const ConfigCheck check("ElmConfig");
  check.at_least("hidden_neurons", hidden_neurons, 1);
  check.positive("input_weight_range", input_weight_range);
  check.fraction("input_weight_density", input_weight_density);
  check.input_range(input_lo, input_hi);
  check.nested("ip", ip);
  check.nested("readout", readout);
}

Elm::Elm(ElmConfig config) : config_(config) { config_.validate(); }

void Elm::fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) {
  check_training_data(inputs, targets, "Elm::fit");
  if (inputs.rows() < 2) throw std::invalid_argument("Elm::fit: need at least 2 samples");
  fitted_ = false;
  std::mt19937_64 rng(config_.seed);
  input_scaler_ = LinearScaler::fit(inputs, config_.input_lo, config_.input_hi);
  input_weights_ = random_sparse_weights(config_.hidden_neurons, static_cast<int>(inputs.cols()),
                                         config_.input_weight_range, config_.input_weight_density, rng);
  const Eigen::MatrixXd sums = input_scaler_.transform_rows(inputs) * input_weights_.transpose();
  if (config_.intrinsic_plasticity) {
    gains_ = fit_batch_intrinsic_plasticity(sums, config_.ip, rng);
  } else {
    gains_.slope = Eigen::VectorXd::Ones(config_.hidden_neurons);
    gains_.bias = Eigen::VectorXd::Zero(config_.hidden_neurons);
  }
  readout_ = fit_ridge(gains_.activate(sums), targets, config_.readout);
  fitted_ = true;
}

Eigen::MatrixXd Elm::synaptic_sums(const Eigen::MatrixXd& inputs) const {
  check_prediction_inputs(inputs, input_weights_.cols(), fitted_, "Elm");
  return input_scaler_.transform_rows(inputs) * input_weights_.transpose();
}

Eigen::MatrixXd Elm::hidden_activations(const Eigen::MatrixXd& inputs) const {
  return gains_.activate(synaptic_sums(inputs));
}

Eigen::MatrixXd Elm::predict(const Eigen::MatrixXd& inputs) const {
  return readout_.apply(hidden_activations(inputs));
}

}  // namespace eyehand::learner
