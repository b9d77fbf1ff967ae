#include "tools/protocols/metrics.h"

#include <gtest/gtest.h>

namespace eyehand::protocols {
namespace {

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
