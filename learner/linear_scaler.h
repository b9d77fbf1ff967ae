// Per-dimension linear maps between a signal's training range and a target interval,
// kept with a trained network so that its outputs can be mapped back to physical units.
#pragma once

#include <Eigen/Core>

namespace eyehand::learner {

// Maps each column of a sample matrix (rows = samples) from [in_min, in_max] to
// [out_lo, out_hi] and back. Values outside the training range map outside the
// target interval (no clamping): the caller decides whether that is an error.
class LinearScaler {
 public:
  LinearScaler() = default;
  // Fits the input range to the data's per-column minimum and maximum. A constant column
  // maps to the middle of the target interval. Throws std::invalid_argument on an empty
  // matrix, non-finite values, or out_lo >= out_hi.
  static LinearScaler fit(const Eigen::MatrixXd& samples, double out_lo = 0.0, double out_hi = 1.0);
  // From explicit ranges (for instance joint limits). Same checks as fit().
  static LinearScaler from_range(const Eigen::VectorXd& in_min, const Eigen::VectorXd& in_max,
                                 double out_lo = 0.0, double out_hi = 1.0);

  Eigen::VectorXd transform(const Eigen::VectorXd& x) const;
  Eigen::VectorXd inverse(const Eigen::VectorXd& y) const;
  Eigen::MatrixXd transform_rows(const Eigen::MatrixXd& samples) const;
  Eigen::MatrixXd inverse_rows(const Eigen::MatrixXd& samples) const;
  // Scale of the map (output units per input unit), per dimension: converts a
  // difference, not a position.
  const Eigen::VectorXd& gain() const { return gain_; }

  int dimension() const { return static_cast<int>(in_min_.size()); }
  const Eigen::VectorXd& in_min() const { return in_min_; }
  const Eigen::VectorXd& in_max() const { return in_max_; }
  double out_lo() const { return out_lo_; }
  double out_hi() const { return out_hi_; }

 private:
  Eigen::VectorXd in_min_, in_max_, gain_;
  double out_lo_ = 0.0, out_hi_ = 1.0;
};

}  // namespace eyehand::learner
