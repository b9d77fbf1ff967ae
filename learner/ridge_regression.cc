#include "learner/ridge_regression.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <stdexcept>
#include <string>

namespace eyehand::learner {

void RidgeConfig::validate() const {
  if (!(std::isfinite(alpha) && alpha >= 0))
    throw std::invalid_argument("RidgeConfig.alpha must be finite and >= 0, got " + std::to_string(alpha));
}

Eigen::MatrixXd LinearReadout::apply(const Eigen::MatrixXd& features) const {
  if (features.cols() != weights.rows())
    throw std::invalid_argument("LinearReadout::apply: " + std::to_string(features.cols()) +
                                " feature columns, expected " + std::to_string(weights.rows()));
  Eigen::MatrixXd out = features * weights;
  out.rowwise() += bias;
  return out;
}

LinearReadout fit_ridge(const Eigen::MatrixXd& features, const Eigen::MatrixXd& targets,
                        const RidgeConfig& config) {
  config.validate();
  check_training_data(features, targets, "fit_ridge");
  LinearReadout r;
  Eigen::MatrixXd f = features;
  Eigen::MatrixXd v = targets;
  Eigen::RowVectorXd f_mean = Eigen::RowVectorXd::Zero(f.cols());
  Eigen::RowVectorXd v_mean = Eigen::RowVectorXd::Zero(v.cols());
  if (config.bias) {
    // An unpenalised bias is the same as centring: it also keeps the normal matrix better
    // conditioned than appending a column of ones.
    f_mean = f.colwise().mean();
    v_mean = v.colwise().mean();
    f.rowwise() -= f_mean;
    v.rowwise() -= v_mean;
  }
  Eigen::MatrixXd normal = f.transpose() * f;
  normal.diagonal().array() += config.alpha;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-15))
    throw std::domain_error("fit_ridge: normal matrix is singular (alpha = " + std::to_string(config.alpha) +
                            ", " + std::to_string(f.cols()) + " features, " + std::to_string(f.rows()) +
                            " samples)");
  r.weights = ldlt.solve(f.transpose() * v);
  r.bias = v_mean - f_mean * r.weights;
  return r;
}

RidgeRegression::RidgeRegression(RidgeConfig config) : config_(config) { config_.validate(); }

void RidgeRegression::fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) {
  readout_ = fit_ridge(inputs, targets, config_);
  fitted_ = true;
}

Eigen::MatrixXd RidgeRegression::predict(const Eigen::MatrixXd& inputs) const {
  check_prediction_inputs(inputs, readout_.weights.rows(), fitted_, "RidgeRegression::predict");
  return readout_.apply(inputs);
}

}  // namespace eyehand::learner
