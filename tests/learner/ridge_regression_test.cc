#include "learner/ridge_regression.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace eyehand::learner {
namespace {

Eigen::MatrixXd random_matrix(int rows, int cols, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = uniform_between(rng, -1.0, 1.0);
  return m;
}

TEST(RidgeRegression, RecoversKnownLinearMapWithBiasExactly) {
  const Eigen::MatrixXd f = random_matrix(200, 5, 1);
  const Eigen::MatrixXd w = random_matrix(5, 3, 2);
  const Eigen::RowVectorXd b = random_matrix(1, 3, 3);
  Eigen::MatrixXd v = f * w;
  v.rowwise() += b;
  const LinearReadout r = fit_ridge(f, v, {0.0, true});
  EXPECT_LT((r.weights - w).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.bias - b).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.apply(f) - v).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RidgeRegression, RecoversKnownLinearMapWithoutBiasExactly) {
  const Eigen::MatrixXd f = random_matrix(50, 4, 4);
  const Eigen::MatrixXd w = random_matrix(4, 7, 5);
  const LinearReadout r = fit_ridge(f, f * w, {0.0, false});
  EXPECT_LT((r.weights - w).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(r.bias.cwiseAbs().maxCoeff(), 0.0);
}

// Ridge without bias is least squares on the stacked system [F; sqrt(alpha) I] W = [V; 0],
// solved here independently by Householder QR.
TEST(RidgeRegression, MatchesStackedLeastSquares) {
  const Eigen::MatrixXd f = random_matrix(30, 6, 6);
  const Eigen::MatrixXd v = random_matrix(30, 2, 7);
  const double alpha = 0.7;
  Eigen::MatrixXd a(36, 6);
  a << f, std::sqrt(alpha) * Eigen::MatrixXd::Identity(6, 6);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(36, 2);
  rhs.topRows(30) = v;
  const Eigen::MatrixXd expected = a.householderQr().solve(rhs);
  const LinearReadout r = fit_ridge(f, v, {alpha, false});
  EXPECT_LT((r.weights - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RidgeRegression, WeightsShrinkAsAlphaGrows) {
  const Eigen::MatrixXd f = random_matrix(100, 5, 8);
  const Eigen::MatrixXd v = f * random_matrix(5, 3, 9) + 0.1 * random_matrix(100, 3, 10);
  double previous = INFINITY;
  for (double alpha : {0.0, 0.01, 1.0, 10.0, 100.0, 1e4, 1e8}) {
    const double norm = fit_ridge(f, v, {alpha, true}).weights.norm();
    EXPECT_LT(norm, previous) << "alpha " << alpha;
    previous = norm;
  }
  EXPECT_LT(previous, 1e-5);
}

TEST(RidgeRegression, BiasIsNotPenalised) {
  const Eigen::MatrixXd f = random_matrix(80, 3, 11);
  const Eigen::MatrixXd v = random_matrix(80, 2, 12);
  const LinearReadout r = fit_ridge(f, v, {5.0, true});
  const LinearReadout shifted = fit_ridge(f, (v.array() + 100.0).matrix(), {5.0, true});
  EXPECT_LT((shifted.weights - r.weights).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(shifted.bias[0] - r.bias[0], 100.0, 1e-9);
}

TEST(RidgeRegression, RejectsNonFiniteDataNamingRowAndColumn) {
  Eigen::MatrixXd f = random_matrix(10, 4, 13);
  const Eigen::MatrixXd v = random_matrix(10, 2, 14);
  f(3, 2) = NAN;
  try {
    fit_ridge(f, v, {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 3 column 2"), std::string::npos) << e.what();
  }
  Eigen::MatrixXd bad_v = v;
  bad_v(7, 1) = INFINITY;
  RidgeRegression model;
  try {
    model.fit(random_matrix(10, 4, 13), bad_v);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("target row 7 column 1"), std::string::npos) << e.what();
  }
}

TEST(RidgeRegression, RejectsBadConfigAndShapes) {
  try {
    RidgeConfig{-1.0, true}.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RidgeRegression(RidgeConfig{NAN, true}), std::invalid_argument);
  EXPECT_THROW(fit_ridge(random_matrix(10, 2, 1), random_matrix(9, 2, 1), {}), std::invalid_argument);
  RidgeRegression model;
  EXPECT_THROW(model.predict(random_matrix(3, 2, 1)), std::logic_error);
  model.fit(random_matrix(10, 2, 1), random_matrix(10, 3, 2));
  EXPECT_THROW(model.predict(random_matrix(3, 4, 1)), std::invalid_argument);
}

TEST(RidgeRegression, SingularProblemWithoutRegularisationThrows) {
  Eigen::MatrixXd f = random_matrix(20, 3, 15);
  f.col(2) = f.col(0);
  EXPECT_THROW(fit_ridge(f, random_matrix(20, 1, 16), {0.0, false}), std::domain_error);
  EXPECT_NO_THROW(fit_ridge(f, random_matrix(20, 1, 16), {1e-6, false}));
}

}  // namespace
}  // namespace eyehand::learner
