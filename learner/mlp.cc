#include "learner/mlp.h"

#include "learner/config_check.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace eyehand::learner {

void MlpConfig::validate() const {
  const ConfigCheck check("MlpConfig");
  check.at_least("hidden_neurons", hidden_neurons, 1);
  check.positive("learning_rate", learning_rate);
  check.at_least("max_epochs", max_epochs, 1);
  check.at_least("stop_window", stop_window, 1);
  check.non_negative("stop_relative_decrease", stop_relative_decrease);
  check.input_range(input_lo, input_hi);
  check.positive("init_range", init_range);
}

Mlp::Mlp(MlpConfig config) : config_(config) { config_.validate(); }

Eigen::MatrixXd Mlp::forward(const Eigen::MatrixXd& x, Eigen::MatrixXd* hidden) const {
  Eigen::MatrixXd h = x * w1_.transpose();
  h.rowwise() += b1_.transpose();
  h = h.array().tanh().matrix();
  Eigen::MatrixXd out = h * w2_.transpose();
  out.rowwise() += b2_.transpose();
  if (hidden) *hidden = std::move(h);
  return out;
}

void Mlp::fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) {
  check_training_data(inputs, targets, "Mlp::fit");
  fitted_ = false;
  summary_ = {};
  std::mt19937_64 rng(config_.seed);
  input_scaler_ = LinearScaler::fit(inputs, config_.input_lo, config_.input_hi);
  const Eigen::MatrixXd x = input_scaler_.transform_rows(inputs);
  const auto p = x.cols(), q = targets.cols();
  const int h = config_.hidden_neurons;
  auto draw = [&](Eigen::Index rows, Eigen::Index cols) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r)
      for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = uniform_between(rng, -config_.init_range, config_.init_range);
    return m;
  };
  w1_ = draw(h, p);
  b1_ = draw(h, 1);
  w2_ = draw(q, h);
  b2_ = draw(q, 1);

  const double entries = static_cast<double>(targets.size());
  Eigen::MatrixXd best_w1 = w1_, best_w2 = w2_;
  Eigen::VectorXd best_b1 = b1_, best_b2 = b2_;
  double best_mse = INFINITY;
  Eigen::MatrixXd hidden;
  auto& history = summary_.mse_per_epoch;
  history.reserve(static_cast<std::size_t>(config_.max_epochs) + 1);
  for (int epoch = 0;; ++epoch) {
    const Eigen::MatrixXd error = forward(x, &hidden) - targets;  // N x q
    const double mse = error.squaredNorm() / entries;
    history.push_back(mse);
    if (!std::isfinite(mse) || mse > 1e6 * history.front()) {
      summary_.diverged = true;
      break;
    }
    if (mse < best_mse) {
      best_mse = mse;
      summary_.best_epoch = epoch;
      best_w1 = w1_, best_w2 = w2_, best_b1 = b1_, best_b2 = b2_;
    }
    if (epoch >= config_.stop_window) {
      const double before = history[static_cast<std::size_t>(epoch - config_.stop_window)];
      if (before - mse < config_.stop_relative_decrease * before) {
        summary_.stabilised = true;
        break;
      }
    }
    if (epoch == config_.max_epochs) break;
    // Back-propagation of E = 1/(2N) ||error||^2 (batch_mean) or N E (batch_sum).
    const Eigen::MatrixXd delta_hidden =
        ((error * w2_).array() * (1.0 - hidden.array().square())).matrix();  // N x h
    const double step = config_.gradient == MlpGradient::batch_mean
                            ? config_.learning_rate / static_cast<double>(x.rows())
                            : config_.learning_rate;
    w2_ -= step * (error.transpose() * hidden);
    b2_ -= step * error.colwise().sum().transpose();
    w1_ -= step * (delta_hidden.transpose() * x);
    b1_ -= step * delta_hidden.colwise().sum().transpose();
    summary_.epochs = epoch + 1;
  }
  w1_ = best_w1, w2_ = best_w2, b1_ = best_b1, b2_ = best_b2;
  summary_.training_mse = best_mse;
  if (!std::isfinite(best_mse))
    throw std::runtime_error("Mlp::fit: training error not finite from the start (seed " +
                             std::to_string(config_.seed) + ")");
  fitted_ = true;
}

Eigen::MatrixXd Mlp::predict(const Eigen::MatrixXd& inputs) const {
  check_prediction_inputs(inputs, w1_.cols(), fitted_, "Mlp::predict");
  return forward(input_scaler_.transform_rows(inputs), nullptr);
}

}  // namespace eyehand::learner
