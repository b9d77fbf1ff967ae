#include "learner/intrinsic_plasticity.h"

#include "learner/regressor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::learner {

void IntrinsicPlasticityConfig::validate() const {
  if (!(target_mean > 0 && target_mean < 0.5))
    throw std::invalid_argument("IntrinsicPlasticityConfig.target_mean must be in (0, 0.5), got " +
                                std::to_string(target_mean));
  if (!(std::isfinite(ridge_alpha) && ridge_alpha >= 0))
    throw std::invalid_argument("IntrinsicPlasticityConfig.ridge_alpha must be finite and >= 0, got " +
                                std::to_string(ridge_alpha));
  if (!(clip > 0 && clip < 0.1))
    throw std::invalid_argument("IntrinsicPlasticityConfig.clip must be in (0, 0.1), got " + std::to_string(clip));
}

Eigen::MatrixXd logistic(const Eigen::MatrixXd& x) {
  return (1.0 + (-x.array()).exp()).inverse().matrix();
}

Eigen::MatrixXd NeuronGains::activate(const Eigen::MatrixXd& synaptic_sums) const {
  if (synaptic_sums.cols() != slope.size())
    throw std::invalid_argument("NeuronGains::activate: " + std::to_string(synaptic_sums.cols()) +
                                " neurons given, gains for " + std::to_string(slope.size()));
  Eigen::MatrixXd z = synaptic_sums * slope.asDiagonal();
  z.rowwise() += bias.transpose();
  return logistic(z);
}

NeuronGains fit_batch_intrinsic_plasticity(const Eigen::MatrixXd& synaptic_sums,
                                           const IntrinsicPlasticityConfig& config, std::mt19937_64& rng) {
  config.validate();
  if (synaptic_sums.rows() < 2)
    throw std::invalid_argument("fit_batch_intrinsic_plasticity: need at least 2 samples, got " +
                                std::to_string(synaptic_sums.rows()));
  require_finite(synaptic_sums, "fit_batch_intrinsic_plasticity", "synaptic sum");
  const Eigen::Index n = synaptic_sums.rows();
  const Eigen::Index h = synaptic_sums.cols();
  const double mu = config.target_mean;
  // Inverse CDF of the exponential truncated to [0, 1): t = -mu ln(1 - u (1 - e^{-1/mu})).
  const double mass_below_one = -std::expm1(-1.0 / mu);
  NeuronGains gains;
  gains.slope.resize(h);
  gains.bias.resize(h);
  std::vector<double> x(static_cast<std::size_t>(n)), logit_t(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < h; ++i) {
    for (Eigen::Index k = 0; k < n; ++k) x[static_cast<std::size_t>(k)] = synaptic_sums(k, i);
    for (auto& l : logit_t) {
      double t = -mu * std::log1p(-unit_uniform(rng) * mass_below_one);
      t = std::clamp(t, config.clip, 1.0 - config.clip);
      l = std::log(t / (1.0 - t));
    }
    std::sort(x.begin(), x.end());
    std::sort(logit_t.begin(), logit_t.end());  // logit is increasing: same order as t
    // Normal equations of the 2x2 problem [x 1] (a b)^T ~ logit(t).
    double sxx = 0, sx = 0, sxl = 0, sl = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      sxx += x[k] * x[k];
      sx += x[k];
      sxl += x[k] * logit_t[k];
      sl += logit_t[k];
    }
    Eigen::Matrix2d a;
    a << sxx + config.ridge_alpha, sx, sx, static_cast<double>(n) + config.ridge_alpha;
    const Eigen::Vector2d rhs(sxl, sl);
    const Eigen::Vector2d ab = a.ldlt().solve(rhs);
    gains.slope[i] = ab[0];
    gains.bias[i] = ab[1];
  }
  return gains;
}

}  // namespace eyehand::learner
