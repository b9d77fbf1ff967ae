// A known smooth 4-to-7 map shaped like the pointing task, for the learner tests: inputs
// are pixel-like coordinates (i_L, j_L, i_R, j_R) of a point, outputs seven "joint angles"
// y_k = sin(a_k . x + b_k) of the normalised coordinates x in [-1, 1]^4, where every a_k
// mixes the mean horizontal and vertical image positions (the pointing direction) with a
// weaker disparity term (depth), as the real joints do.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <random>

namespace eyehand::learner::testing {

struct SyntheticSet {
  Eigen::MatrixXd inputs;   // N x 4, pixels in [60, 260]
  Eigen::MatrixXd targets;  // N x 7, radians
};

// Gain on the phases: 1.5 makes the map curved enough that the best linear fit misses it
// (relative RMSE about 0.2) while the small paper-sized networks can follow it.
inline constexpr double kGain = 1.5;
inline Eigen::MatrixXd synthetic_map(const Eigen::MatrixXd& pixels) {
  // Rows: weights on (horizontal mean, vertical mean, disparity); b_k in the last column.
  static const double coeff[7][4] = {{1.0, 0.2, 0.3, 0.1},  {-0.6, 0.9, 0.1, -0.4}, {0.4, -0.8, 0.2, 0.7},
                                     {0.9, 0.6, -0.3, 0.0}, {-1.1, -0.3, 0.2, 0.3}, {0.3, 1.0, 0.4, -0.2},
                                     {0.7, -0.5, -0.2, 0.5}};
  Eigen::MatrixXd y(pixels.rows(), 7);
  for (Eigen::Index r = 0; r < pixels.rows(); ++r) {
    const Eigen::Vector4d x = (pixels.row(r).transpose().array() - 160.0) / 100.0;
    const double horizontal = 0.5 * (x[0] + x[2]), vertical = 0.5 * (x[1] + x[3]), disparity = x[0] - x[2];
    for (int k = 0; k < 7; ++k)
      y(r, k) = std::sin(kGain * (coeff[k][0] * horizontal + coeff[k][1] * vertical + coeff[k][2] * disparity) + coeff[k][3]);
  }
  return y;
}

// n samples, inputs uniform in [60, 260] pixels, drawn from the seed.
inline SyntheticSet synthetic_set(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  SyntheticSet s;
  s.inputs.resize(n, 4);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < 4; ++c) s.inputs(r, c) = 60.0 + 200.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  s.targets = synthetic_map(s.inputs);
  return s;
}

// RMSE over all outputs divided by the mean per-output standard deviation of the targets:
// 1 for predicting each output's mean, 0 for a perfect fit.
inline double relative_rmse(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& targets) {
  const double rmse = std::sqrt((predicted - targets).squaredNorm() / static_cast<double>(targets.size()));
  const Eigen::RowVectorXd mean = targets.colwise().mean();
  const double spread =
      std::sqrt((targets.rowwise() - mean).squaredNorm() / static_cast<double>(targets.size()));
  return rmse / spread;
}

}  // namespace eyehand::learner::testing
