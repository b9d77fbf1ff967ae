#include "learner/static_reservoir.h"

#include "learner/ridge_regression.h"
#include "tests/learner/pointing_synthetic.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <string>

namespace eyehand::learner {
namespace {

using testing::relative_rmse;
using testing::synthetic_set;

TEST(StaticReservoir, SpectralRadiusIsScaledTo099) {
  const auto train = synthetic_set(50, 1);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    StaticReservoirConfig config;
    config.seed = seed;
    StaticReservoir src(config);
    src.fit(train.inputs, train.targets);
    // Checked with the complex solver, a different algorithm from the one used to scale.
    const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(src.reservoir_weights().cast<std::complex<double>>());
    EXPECT_NEAR(solver.eigenvalues().cwiseAbs().maxCoeff(), 0.99, 1e-9) << "seed " << seed;
    EXPECT_NEAR(src.measured_spectral_radius(), 0.99, 1e-9);
    for (Eigen::Index r = 0; r < 50; ++r)
      EXPECT_EQ((src.reservoir_weights().row(r).array() != 0).count(), 10) << "row " << r;
  }
}

TEST(StaticReservoir, StateConvergesForEveryClampedTrainingInput) {
  const auto train = synthetic_set(391, 11);
  StaticReservoir src;
  src.fit(train.inputs, train.targets);
  const SettleStats& stats = src.training_settle_stats();
  EXPECT_EQ(stats.samples, 391);
  EXPECT_EQ(stats.not_converged, 0);
  EXPECT_LT(stats.max_last_update, src.config().convergence_tolerance);
  EXPECT_LT(stats.max_iterations_used, src.config().max_iterations);
  // The settled states are fixed points of the dynamics: one more update barely moves them.
  const Eigen::MatrixXd y = src.settled_states(train.inputs);
  Eigen::MatrixXd drive = src.input_scaler().transform_rows(train.inputs) * src.input_weights().transpose() +
                          y * src.reservoir_weights().transpose();
  const Eigen::MatrixXd next = (1.0 + (-drive.array()).exp()).inverse().matrix();
  EXPECT_LT((next - y).rowwise().norm().maxCoeff(), 1e-9);
}

TEST(StaticReservoir, IterationCapIsReportedNotHidden) {
  const auto train = synthetic_set(40, 2);
  StaticReservoirConfig config;
  config.max_iterations = 2;
  StaticReservoir src(config);
  src.fit(train.inputs, train.targets);
  EXPECT_EQ(src.training_settle_stats().not_converged, 40);
  EXPECT_EQ(src.training_settle_stats().max_iterations_used, 2);
  SettleStats stats;
  src.predict(train.inputs, stats);
  EXPECT_EQ(stats.not_converged, 40);
}

// Noise-free targets: the test error is approximation error. The best linear fit scores
// about 0.2 (relative RMSE); the paper-configured reservoir measures 0.118-0.136 on seeds
// 1-4, so it must beat the linear fit and stay under 0.16.
TEST(StaticReservoir, FitsSmoothPointingLikeMap) {
  const auto train = synthetic_set(391, 11), test = synthetic_set(100, 12);
  RidgeRegression linear({1e-9, true});
  linear.fit(train.inputs, train.targets);
  StaticReservoir src;
  src.fit(train.inputs, train.targets);
  const double error = relative_rmse(src.predict(test.inputs), test.targets);
  EXPECT_LT(error, 0.16);
  EXPECT_LT(error, relative_rmse(linear.predict(test.inputs), test.targets));
}

TEST(StaticReservoir, SameSeedGivesBitIdenticalPredictions) {
  const auto train = synthetic_set(150, 1), test = synthetic_set(40, 2);
  StaticReservoirConfig config;
  config.seed = 77;
  StaticReservoir a(config), b(config);
  a.fit(train.inputs, train.targets);
  b.fit(train.inputs, train.targets);
  EXPECT_TRUE((a.predict(test.inputs).array() == b.predict(test.inputs).array()).all());
  config.seed = 78;
  StaticReservoir c(config);
  c.fit(train.inputs, train.targets);
  EXPECT_FALSE((a.predict(test.inputs).array() == c.predict(test.inputs).array()).all());
}

TEST(StaticReservoir, RejectsBadConfigByFieldName) {
  auto expect_field = [](StaticReservoirConfig c, const std::string& field) {
    try {
      c.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  StaticReservoirConfig c;
  EXPECT_NO_THROW(c.validate());
  c.neurons = 0;
  expect_field(c, "StaticReservoirConfig.neurons");
  c = {};
  c.reservoir_density = 0;
  expect_field(c, "StaticReservoirConfig.reservoir_density");
  c = {};
  c.spectral_radius = -1;
  expect_field(c, "StaticReservoirConfig.spectral_radius");
  c = {};
  c.convergence_tolerance = 0;
  expect_field(c, "StaticReservoirConfig.convergence_tolerance");
  c = {};
  c.max_iterations = 0;
  expect_field(c, "StaticReservoirConfig.max_iterations");
  c = {};
  c.input_lo = 0.95;
  expect_field(c, "StaticReservoirConfig.input_lo");
  c = {};
  c.readout.alpha = -1e-6;
  expect_field(c, "StaticReservoirConfig.readout: RidgeConfig.alpha");
}

TEST(StaticReservoir, RejectsNonFiniteTrainingDataNamingRowAndColumn) {
  auto train = synthetic_set(20, 3);
  train.inputs(11, 3) = NAN;
  StaticReservoir src;
  try {
    src.fit(train.inputs, train.targets);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("input row 11 column 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eyehand::learner
