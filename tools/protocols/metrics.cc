#include "tools/protocols/metrics.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

namespace eyehand::protocols {
namespace {
void check_same_shape(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.rows() == 0)
    throw std::invalid_argument(std::string(what) + ": shapes " + std::to_string(a.rows()) + "x" +
                                std::to_string(a.cols()) + " and " + std::to_string(b.rows()) + "x" +
                                std::to_string(b.cols()) + " differ or are empty");
}
}  // namespace

Eigen::VectorXd rmse(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual) {
  check_same_shape(predicted, actual, "rmse");
  return ((predicted - actual).array().square().colwise().sum() / static_cast<double>(actual.rows()))
      .sqrt()
      .transpose();
}

Eigen::VectorXd wrong_direction_ratio(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual,
                                      double threshold) {
  check_same_shape(predicted, actual, "wrong_direction_ratio");
  Eigen::VectorXd ratio(actual.cols());
  for (Eigen::Index c = 0; c < actual.cols(); ++c) {
    Eigen::Index wrong = 0;
    for (Eigen::Index r = 0; r < actual.rows(); ++r)
      if (std::abs(actual(r, c)) > threshold && predicted(r, c) * actual(r, c) < 0) ++wrong;
    ratio[c] = static_cast<double>(wrong) / static_cast<double>(actual.rows());
  }
  return ratio;
}

Eigen::VectorXd change_independent_wrong_direction(const Eigen::MatrixXd& actual, const Eigen::VectorXd& error_sd,
                                                   double threshold) {
  if (actual.rows() == 0 || error_sd.size() != actual.cols())
    throw std::invalid_argument("change_independent_wrong_direction: " + std::to_string(actual.rows()) + "x" +
                                std::to_string(actual.cols()) + " changes against " +
                                std::to_string(error_sd.size()) + " error spreads");
  Eigen::VectorXd ratio(actual.cols());
  for (Eigen::Index c = 0; c < actual.cols(); ++c) {
    if (!(error_sd[c] > 0) || !std::isfinite(error_sd[c]))
      throw std::invalid_argument("change_independent_wrong_direction: error spread " + std::to_string(error_sd[c]) +
                                  " of column " + std::to_string(c) + " must be positive");
    double sum = 0;
    for (Eigen::Index r = 0; r < actual.rows(); ++r) {
      const double change = std::abs(actual(r, c));
      // Phi(-z) = erfc(z / sqrt 2) / 2: the chance that the error carries the prediction past zero.
      if (change > threshold) sum += 0.5 * std::erfc(change / (error_sd[c] * std::sqrt(2.0)));
    }
    ratio[c] = sum / static_cast<double>(actual.rows());
  }
  return ratio;
}

std::vector<double> rmse_by_magnitude(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual,
                                      Eigen::Index column, const Eigen::VectorXd& key,
                                      const std::vector<double>& edges) {
  check_same_shape(predicted, actual, "rmse_by_magnitude");
  if (key.size() != actual.rows() || column < 0 || column >= actual.cols())
    throw std::invalid_argument("rmse_by_magnitude: " + std::to_string(key.size()) + " keys for " +
                                std::to_string(actual.rows()) + " rows, column " + std::to_string(column));
  if (edges.size() < 2 || !std::is_sorted(edges.begin(), edges.end(), std::less_equal<>()))
    throw std::invalid_argument("rmse_by_magnitude: the bin edges must be at least two and increasing");
  const std::size_t bins = edges.size() - 1;
  std::vector<double> sum_sq(bins, 0.0);
  std::vector<long> count(bins, 0);
  for (Eigen::Index r = 0; r < actual.rows(); ++r) {
    const double k = std::abs(key[r]);
    if (k < edges.front() || k > edges.back()) continue;
    const auto upper = std::upper_bound(edges.begin(), edges.end(), k);
    const std::size_t b = std::min<std::size_t>(static_cast<std::size_t>(upper - edges.begin()) - 1, bins - 1);
    const double e = predicted(r, column) - actual(r, column);
    sum_sq[b] += e * e;
    ++count[b];
  }
  std::vector<double> out(bins);
  for (std::size_t b = 0; b < bins; ++b)
    out[b] = count[b] > 0 ? std::sqrt(sum_sq[b] / static_cast<double>(count[b]))
                          : std::numeric_limits<double>::quiet_NaN();
  return out;
}

ErrorTails error_tails(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual) {
  check_same_shape(predicted, actual, "error_tails");
  const Eigen::MatrixXd e = predicted - actual;
  const Eigen::VectorXd r = rmse(predicted, actual);
  ErrorTails out{Eigen::VectorXd::Zero(e.cols()), Eigen::VectorXd::Zero(e.cols())};
  for (Eigen::Index c = 0; c < e.cols(); ++c) {
    const Eigen::ArrayXd centred = e.col(c).array() - e.col(c).mean();
    const double m2 = centred.square().mean();
    out.kurtosis[c] = m2 > 0 ? centred.square().square().mean() / (m2 * m2) : std::nan("");
    out.beyond_3_rmse[c] = (e.col(c).array().abs() > 3 * r[c]).cast<double>().mean();
  }
  return out;
}

ChangeSpread change_spread(const Eigen::MatrixXd& changes, double small) {
  if (changes.rows() == 0) throw std::invalid_argument("change_spread: no rows");
  ChangeSpread out{Eigen::VectorXd::Zero(changes.cols()), Eigen::VectorXd::Zero(changes.cols())};
  for (Eigen::Index c = 0; c < changes.cols(); ++c) {
    std::vector<double> a(changes.rows());
    for (Eigen::Index r = 0; r < changes.rows(); ++r) a[r] = std::abs(changes(r, c));
    std::sort(a.begin(), a.end());
    const std::size_t n = a.size();
    out.median_abs[c] = n % 2 ? a[n / 2] : 0.5 * (a[n / 2 - 1] + a[n / 2]);
    out.share_below[c] = static_cast<double>(std::lower_bound(a.begin(), a.end(), small) - a.begin()) / n;
  }
  return out;
}

MeanVar mean_var(const Eigen::VectorXd& values) {
  if (values.size() == 0) throw std::invalid_argument("mean_var: no values");
  MeanVar mv;
  mv.mean = values.mean();
  mv.var = (values.array() - mv.mean).square().mean();
  return mv;
}

Eigen::VectorXd row_distances(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  check_same_shape(a, b, "row_distances");
  return (a - b).rowwise().norm();
}

namespace {
// Squared residuals of the least-squares affine fit, per column summed over rows.
Eigen::VectorXd affine_residual_sq(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
  Eigen::MatrixXd design(x.rows(), x.cols() + 1);
  design << x, Eigen::VectorXd::Ones(x.rows());
  const Eigen::MatrixXd w = design.colPivHouseholderQr().solve(y);
  return (design * w - y).colwise().squaredNorm().transpose();
}
}  // namespace

AffineFitResidual affine_fit_residual(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs,
                                      const std::vector<int>& groups) {
  if (inputs.rows() != outputs.rows() || inputs.rows() <= inputs.cols())
    throw std::invalid_argument("affine_fit_residual: need more rows than inputs, and as many input as output rows");
  AffineFitResidual r;
  const double n = static_cast<double>(inputs.rows());
  r.global = (affine_residual_sq(inputs, outputs) / n).cwiseSqrt();
  if (groups.empty()) return r;
  if (static_cast<Eigen::Index>(groups.size()) != inputs.rows())
    throw std::invalid_argument("affine_fit_residual: one group per row");
  std::map<int, std::vector<Eigen::Index>> rows_of;
  for (Eigen::Index i = 0; i < inputs.rows(); ++i) rows_of[groups[i]].push_back(i);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(outputs.cols());
  double counted = 0;
  for (const auto& [group, rows] : rows_of) {
    if (static_cast<Eigen::Index>(rows.size()) <= inputs.cols() + 1) continue;  // too few to fit
    sum += affine_residual_sq(inputs(rows, Eigen::all), outputs(rows, Eigen::all));
    counted += static_cast<double>(rows.size());
  }
  r.per_group = counted > 0 ? Eigen::VectorXd((sum / counted).cwiseSqrt()) : Eigen::VectorXd();
  return r;
}

PairedDifference paired_bootstrap_rmse(const Eigen::MatrixXd& pred_a, const Eigen::MatrixXd& pred_b,
                                       const Eigen::MatrixXd& actual, int resamples, std::uint64_t seed,
                                       const std::vector<int>& groups) {
  const Eigen::Index n = actual.rows(), cols = actual.cols();
  if (n == 0 || pred_a.rows() != n || pred_b.rows() != n || pred_a.cols() != cols || pred_b.cols() != cols)
    throw std::invalid_argument("paired_bootstrap_rmse: predictions and actual values must have the same non-empty shape");
  if (!groups.empty() && static_cast<Eigen::Index>(groups.size()) != n)
    throw std::invalid_argument("paired_bootstrap_rmse: " + std::to_string(groups.size()) + " groups for " +
                                std::to_string(n) + " rows");
  if (resamples < 10) throw std::invalid_argument("paired_bootstrap_rmse: resamples = " + std::to_string(resamples) + " < 10");
  // The units resampled: single rows, or the rows of each group.
  std::vector<std::vector<Eigen::Index>> units;
  if (groups.empty()) {
    for (Eigen::Index r = 0; r < n; ++r) units.push_back({r});
  } else {
    std::map<int, std::vector<Eigen::Index>> by_group;
    for (Eigen::Index r = 0; r < n; ++r) by_group[groups[r]].push_back(r);
    for (auto& [g, rows] : by_group) units.push_back(std::move(rows));
  }
  const Eigen::ArrayXXd err_a = (pred_a - actual).array().square(), err_b = (pred_b - actual).array().square();
  auto difference = [&](const std::vector<std::size_t>& picks) {
    Eigen::ArrayXd sa = Eigen::ArrayXd::Zero(cols), sb = Eigen::ArrayXd::Zero(cols);
    double count = 0;
    for (std::size_t u : picks)
      for (Eigen::Index r : units[u]) {
        sa += err_a.row(r).transpose();
        sb += err_b.row(r).transpose();
        ++count;
      }
    return Eigen::VectorXd((sa / count).sqrt() - (sb / count).sqrt());
  };
  std::vector<std::size_t> all(units.size());
  for (std::size_t u = 0; u < units.size(); ++u) all[u] = u;
  PairedDifference out;
  out.observed = difference(all);
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> draws(cols);
  std::vector<std::size_t> picks(units.size());
  for (int b = 0; b < resamples; ++b) {
    for (auto& p : picks) p = static_cast<std::size_t>(rng() % units.size());  // the same on every platform
    const Eigen::VectorXd d = difference(picks);
    for (Eigen::Index c = 0; c < cols; ++c) draws[c].push_back(d[c]);
  }
  out.lo.resize(cols);
  out.hi.resize(cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    std::sort(draws[c].begin(), draws[c].end());
    out.lo[c] = draws[c][static_cast<std::size_t>(std::floor(0.025 * (resamples - 1)))];
    out.hi[c] = draws[c][static_cast<std::size_t>(std::ceil(0.975 * (resamples - 1)))];
  }
  return out;
}

}  // namespace eyehand::protocols
