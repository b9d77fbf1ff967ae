#include "tools/protocols/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace eyehand::protocols {
namespace {

TEST(Metrics, ErrorTailsOfAKnownSample) {
  // Errors 0, 0, 0, 0, 0, 0, 0, 0, 3, -3 (mean 0): m2 = 18 / 10, m4 = 162 / 10, kurtosis
  // m4 / m2^2 = 16.2 / 3.24 = 5; RMSE = sqrt(1.8) = 1.342, so no error lies beyond 3 RMSE.
  // Column 1: 999 zeros and one 1: the one error is beyond 3 RMSE (0.0316).
  Eigen::MatrixXd actual = Eigen::MatrixXd::Zero(1000, 2), predicted = Eigen::MatrixXd::Zero(1000, 2);
  Eigen::MatrixXd p10 = Eigen::MatrixXd::Zero(10, 1), a10 = Eigen::MatrixXd::Zero(10, 1);
  p10(8, 0) = 3;
  p10(9, 0) = -3;
  const ErrorTails t = error_tails(p10, a10);
  EXPECT_NEAR(t.kurtosis[0], 5.0, 1e-12);
  EXPECT_EQ(t.beyond_3_rmse[0], 0.0);
  predicted(0, 1) = 1.0;
  const ErrorTails u = error_tails(predicted, actual);
  EXPECT_NEAR(u.beyond_3_rmse[1], 0.001, 1e-15);
  EXPECT_TRUE(std::isnan(u.kurtosis[0]));  // no spread: no kurtosis
  // A large Gaussian sample: kurtosis near 3, 0.27 % beyond 3 sigma.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss(0.0, 2.0);
  Eigen::MatrixXd g(400000, 1);
  for (Eigen::Index i = 0; i < g.rows(); ++i) g(i, 0) = gauss(rng);
  const ErrorTails n = error_tails(g, Eigen::MatrixXd::Zero(g.rows(), 1));
  EXPECT_NEAR(n.kurtosis[0], 3.0, 0.05);
  EXPECT_NEAR(n.beyond_3_rmse[0], 0.0027, 0.0004);
  EXPECT_THROW(error_tails(Eigen::MatrixXd(0, 2), Eigen::MatrixXd(0, 2)), std::invalid_argument);
}

TEST(Metrics, ChangeSpreadMedianAndShareBelow) {
  Eigen::MatrixXd changes(5, 1);
  changes << -4, 0.2, 1, -0.1, 3;  // |c| sorted: 0.1 0.2 1 3 4
  const ChangeSpread s = change_spread(changes, 0.5);
  EXPECT_DOUBLE_EQ(s.median_abs[0], 1.0);
  EXPECT_DOUBLE_EQ(s.share_below[0], 2.0 / 5.0);
  EXPECT_THROW(change_spread(Eigen::MatrixXd(0, 1), 0.5), std::invalid_argument);
}

TEST(Metrics, RmsePerColumnMatchesHandComputation) {
  Eigen::MatrixXd predicted(3, 2), actual(3, 2);
  predicted << 1, 0, 2, 0, 3, 0;
  actual << 0, 0, 0, 0, 0, 4;
  const Eigen::VectorXd e = rmse(predicted, actual);
  EXPECT_DOUBLE_EQ(e[0], std::sqrt((1.0 + 4.0 + 9.0) / 3.0));
  EXPECT_DOUBLE_EQ(e[1], std::sqrt(16.0 / 3.0));
}

TEST(Metrics, WrongDirectionCountsOnlyLargeOppositeChanges) {
  Eigen::MatrixXd predicted(4, 1), actual(4, 1);
  // large and opposite; small and opposite (ignored); large and same; large with zero prediction
  predicted << -1.0, -0.1, 2.0, 0.0;
  actual << 1.0, 0.2, 1.0, -3.0;
  const Eigen::VectorXd ratio = wrong_direction_ratio(predicted, actual, 0.5);
  EXPECT_DOUBLE_EQ(ratio[0], 0.25);
}

// Against two independent computations: noise actually added to the changes and counted
// by wrong_direction_ratio, and the closed form for changes spread evenly over [-M, M],
// (1/M) [F(M) - F(t)] with F(x) = x Phi(-x/s) - s phi(x/s).
TEST(Metrics, ChangeIndependentWrongDirectionMatchesNoiseDrawnAndTheClosedForm) {
  const double threshold = 0.5, max_change = 6.0;
  const Eigen::Vector2d sd(0.85, 1.2);
  const int n = 20000;
  Eigen::MatrixXd even(n, 2);
  for (int i = 0; i < n; ++i) even.row(i).setConstant(-max_change + 2 * max_change * (i + 0.5) / n);
  const Eigen::VectorXd expected = change_independent_wrong_direction(even, sd, threshold);
  for (int c = 0; c < 2; ++c) {
    const double s = sd[c];
    const auto phi = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI); };
    const auto upper_tail = [](double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); };
    const auto f = [&](double x) { return x * upper_tail(x / s) - s * phi(x / s); };
    // The grid's step (0.0006) moves the threshold by up to half a step: about 1e-5 of ratio.
    EXPECT_NEAR(expected[c], (f(max_change) - f(threshold)) / max_change, 3e-5);
  }
  std::mt19937_64 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd noisy = even;
  Eigen::VectorXd counted = Eigen::VectorXd::Zero(2);
  const int draws = 50;  // 50 noise draws of every change: a million samples
  for (int r = 0; r < draws; ++r) {
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 2; ++c) noisy(i, c) = even(i, c) + sd[c] * unit(rng);
    counted += wrong_direction_ratio(noisy, even, threshold) / draws;
  }
  // The binomial standard error of a ratio near 3 % over a million samples is 0.00017.
  EXPECT_NEAR(counted[0], expected[0], 0.0008);
  EXPECT_NEAR(counted[1], expected[1], 0.0008);
  EXPECT_GT(expected[1], expected[0]);  // a wider error turns more changes around
  EXPECT_THROW(change_independent_wrong_direction(even, Eigen::Vector2d(0.0, 1.0), threshold), std::invalid_argument);
  EXPECT_THROW(change_independent_wrong_direction(even, Eigen::Vector3d(1, 1, 1), threshold), std::invalid_argument);
}

TEST(Metrics, RmseByMagnitudeBinsRowsByTheKeysSize) {
  Eigen::MatrixXd predicted(5, 2), actual = Eigen::MatrixXd::Zero(5, 2);
  predicted << 1, 9, 3, 9, 2, 9, 4, 9, 5, 9;
  Eigen::VectorXd key(5);
  key << 0.2, -0.4, 1.0, -2.0, 7.0;  // |key|: bin 0, bin 0, bin 1, bin 1 (closed end), outside
  const std::vector<double> r = rmse_by_magnitude(predicted, actual, 0, key, {0.0, 0.5, 2.0});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0], std::sqrt((1.0 + 9.0) / 2));
  EXPECT_DOUBLE_EQ(r[1], std::sqrt((4.0 + 16.0) / 2));
  EXPECT_TRUE(std::isnan(rmse_by_magnitude(predicted, actual, 0, key, {3.0, 5.0})[0]));
  EXPECT_THROW(rmse_by_magnitude(predicted, actual, 0, key, {1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(rmse_by_magnitude(predicted, actual, 2, key, {0.0, 1.0}), std::invalid_argument);
}

TEST(Metrics, MeanVarIsPopulationVariance) {
  Eigen::VectorXd v(4);
  v << 1, 2, 3, 4;
  const MeanVar mv = mean_var(v);
  EXPECT_DOUBLE_EQ(mv.mean, 2.5);
  EXPECT_DOUBLE_EQ(mv.var, 1.25);
}

TEST(Metrics, ShapeMismatchIsAnError) {
  EXPECT_THROW(rmse(Eigen::MatrixXd(2, 2), Eigen::MatrixXd(3, 2)), std::invalid_argument);
  EXPECT_THROW(mean_var(Eigen::VectorXd()), std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::protocols

namespace eyehand::protocols {
namespace {

TEST(Metrics, AffineResidualIsZeroForAnAffineMapAndSeparatesGroups) {
  // Two groups, each exactly affine but with different maps: one global map cannot fit
  // both, a map per group fits each exactly.
  Eigen::MatrixXd x(40, 2), y(40, 1);
  std::vector<int> groups(40);
  for (int i = 0; i < 40; ++i) {
    x(i, 0) = std::sin(i);
    x(i, 1) = std::cos(3 * i);
    groups[i] = i < 20 ? 0 : 1;
    y(i, 0) = groups[i] == 0 ? 2 * x(i, 0) - x(i, 1) + 1 : -x(i, 0) + 4 * x(i, 1);
  }
  const AffineFitResidual r = affine_fit_residual(x, y, groups);
  EXPECT_GT(r.global[0], 0.5);
  EXPECT_LT(r.per_group[0], 1e-10);
  const AffineFitResidual single = affine_fit_residual(x.topRows(20), y.topRows(20));
  EXPECT_LT(single.global[0], 1e-10);
}

}  // namespace
}  // namespace eyehand::protocols

namespace eyehand::protocols {
namespace {

// A clearly better predictor gives an interval away from zero; two predictors with the same
// errors in another order give an observed 0 inside it; the interval holds the observed value.
TEST(PairedBootstrap, IntervalsSayWhetherTheDifferenceIsReal) {
  const int n = 200;
  Eigen::MatrixXd actual = Eigen::MatrixXd::Zero(n, 2), good(n, 2), bad(n, 2), shuffled(n, 2);
  for (int i = 0; i < n; ++i) {
    const double e = 0.1 * std::sin(1.7 * i);
    good.row(i) << e, e;
    bad.row(i) << 3 * e, e;
    shuffled.row(i) << 0.1 * std::sin(1.7 * (n - 1 - i)), 0.1 * std::sin(1.7 * (n - 1 - i));
  }
  const PairedDifference d = paired_bootstrap_rmse(good, bad, actual, 500, 7);
  EXPECT_LT(d.observed[0], 0);
  EXPECT_TRUE(d.significant(0));
  EXPECT_LT(d.hi[0], 0);
  EXPECT_LE(d.lo[0], d.observed[0]);
  EXPECT_GE(d.hi[0], d.observed[0]);
  EXPECT_NEAR(d.observed[1], 0.0, 1e-15) << "joint 1 has the same errors in both";
  const PairedDifference same = paired_bootstrap_rmse(good, shuffled, actual, 500, 7);
  EXPECT_NEAR(same.observed[0], 0.0, 1e-12);
  EXPECT_FALSE(same.significant(0));
  // Whole groups resampled: one group of identical rows behaves as one sample.
  std::vector<int> groups(n);
  for (int i = 0; i < n; ++i) groups[i] = i / 20;
  const PairedDifference clustered = paired_bootstrap_rmse(good, bad, actual, 500, 7, groups);
  EXPECT_EQ(clustered.observed[0], d.observed[0]);
  EXPECT_EQ(paired_bootstrap_rmse(good, bad, actual, 500, 7).lo, d.lo) << "the same seed, the same interval";
  EXPECT_THROW(paired_bootstrap_rmse(good, bad, actual, 5, 7), std::invalid_argument);
  EXPECT_THROW(paired_bootstrap_rmse(good, bad, actual, 500, 7, {1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::protocols
