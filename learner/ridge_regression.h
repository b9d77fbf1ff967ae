// Ridge (Tikhonov-regularised) linear regression: the read-out of the ELM and the static
// reservoir, W_out = (Y^T Y + alpha I)^-1 Y^T V, solved by an LDLT factorisation.
#pragma once

#include "learner/regressor.h"

#include <Eigen/Core>

#include <string>

namespace eyehand::learner {

struct RidgeConfig {
  // Regularisation weight alpha (>= 0). With alpha = 0 the problem must be well posed
  // (full column rank), otherwise fit_ridge() throws.
  double alpha = 0.01;
  // Adds a constant column so that outputs can have an offset. The bias is NOT penalised
  // by alpha: the solution equals ridge on mean-centred features and targets, with the
  // bias restoring the means, so it does not depend on where the targets' zero lies.
  bool bias = true;
  // Throws std::invalid_argument naming the field ("alpha") if alpha is negative or not finite.
  void validate() const;
};

// A fitted linear map: outputs = features * weights + bias (bias zero without a bias column).
struct LinearReadout {
  Eigen::MatrixXd weights;  // features x outputs
  Eigen::RowVectorXd bias;  // 1 x outputs
  // features: N x weights.rows() -> N x outputs. Throws std::invalid_argument on a column mismatch.
  Eigen::MatrixXd apply(const Eigen::MatrixXd& features) const;
};

// Solves min ||F W + 1 b - V||^2 + alpha ||W||^2 (b only with config.bias).
// features F: N x m, targets V: N x q, N >= 1. Throws std::invalid_argument on bad shapes,
// non-finite entries (naming row and column) or a bad config, std::domain_error when the
// normal matrix is numerically singular (possible only with alpha = 0).
LinearReadout fit_ridge(const Eigen::MatrixXd& features, const Eigen::MatrixXd& targets,
                        const RidgeConfig& config);

// Ridge regression as a Regressor on the raw inputs (no scaling): a linear baseline for the
// nonlinear learners. Deterministic (there is nothing random).
class RidgeRegression final : public Regressor {
 public:
  // Throws std::invalid_argument if config.validate() does.
  explicit RidgeRegression(RidgeConfig config = {});
  void fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) override;
  Eigen::MatrixXd predict(const Eigen::MatrixXd& inputs) const override;
  std::string name() const override { return "ridge"; }
  bool fitted() const override { return fitted_; }
  const LinearReadout& readout() const { return readout_; }

 private:
  RidgeConfig config_;
  LinearReadout readout_;
  bool fitted_ = false;
};

}  // namespace eyehand::learner
