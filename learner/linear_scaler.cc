#include "learner/linear_scaler.h"

#include <stdexcept>
#include <string>

namespace eyehand::learner {

LinearScaler LinearScaler::from_range(const Eigen::VectorXd& in_min, const Eigen::VectorXd& in_max,
                                      double out_lo, double out_hi) {
  if (in_min.size() == 0 || in_min.size() != in_max.size())
    throw std::invalid_argument("LinearScaler: range vectors must be non-empty and of equal size");
  if (!(out_lo < out_hi))
    throw std::invalid_argument("LinearScaler: out_lo (" + std::to_string(out_lo) +
                                ") must be below out_hi (" + std::to_string(out_hi) + ")");
  if (!in_min.allFinite() || !in_max.allFinite())
    throw std::invalid_argument("LinearScaler: input range is not finite");
  LinearScaler s;
  s.in_min_ = in_min;
  s.in_max_ = in_max;
  s.out_lo_ = out_lo;
  s.out_hi_ = out_hi;
  s.gain_.resize(in_min.size());
  for (Eigen::Index i = 0; i < in_min.size(); ++i) {
    const double span = in_max[i] - in_min[i];
    if (span < 0) throw std::invalid_argument("LinearScaler: in_max below in_min in dimension " + std::to_string(i));
    s.gain_[i] = span > 0 ? (out_hi - out_lo) / span : 0.0;
  }
  return s;
}

LinearScaler LinearScaler::fit(const Eigen::MatrixXd& samples, double out_lo, double out_hi) {
  if (samples.rows() == 0 || samples.cols() == 0)
    throw std::invalid_argument("LinearScaler::fit: no samples");
  if (!samples.allFinite()) throw std::invalid_argument("LinearScaler::fit: samples contain NaN or infinity");
  return from_range(samples.colwise().minCoeff().transpose(), samples.colwise().maxCoeff().transpose(),
                    out_lo, out_hi);
}

Eigen::VectorXd LinearScaler::transform(const Eigen::VectorXd& x) const {
  if (x.size() != in_min_.size()) throw std::invalid_argument("LinearScaler::transform: wrong dimension");
  Eigen::VectorXd y(x.size());
  const double mid = 0.5 * (out_lo_ + out_hi_);
  for (Eigen::Index i = 0; i < x.size(); ++i)
    y[i] = gain_[i] > 0 ? out_lo_ + (x[i] - in_min_[i]) * gain_[i] : mid;
  return y;
}

Eigen::VectorXd LinearScaler::inverse(const Eigen::VectorXd& y) const {
  if (y.size() != in_min_.size()) throw std::invalid_argument("LinearScaler::inverse: wrong dimension");
  Eigen::VectorXd x(y.size());
  for (Eigen::Index i = 0; i < y.size(); ++i)
    x[i] = gain_[i] > 0 ? in_min_[i] + (y[i] - out_lo_) / gain_[i] : in_min_[i];
  return x;
}

Eigen::MatrixXd LinearScaler::transform_rows(const Eigen::MatrixXd& samples) const {
  Eigen::MatrixXd out(samples.rows(), samples.cols());
  for (Eigen::Index r = 0; r < samples.rows(); ++r) out.row(r) = transform(samples.row(r).transpose()).transpose();
  return out;
}

Eigen::MatrixXd LinearScaler::inverse_rows(const Eigen::MatrixXd& samples) const {
  Eigen::MatrixXd out(samples.rows(), samples.cols());
  for (Eigen::Index r = 0; r < samples.rows(); ++r) out.row(r) = inverse(samples.row(r).transpose()).transpose();
  return out;
}

}  // namespace eyehand::learner
