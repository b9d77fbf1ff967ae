#include "learner/mlp.h"

#include "learner/ridge_regression.h"
#include "tests/learner/pointing_synthetic.h"

#include <gtest/gtest.h>

#include <string>

namespace eyehand::learner {
namespace {

using testing::relative_rmse;
using testing::synthetic_set;

// Noise-free targets, so the test error is approximation error only. Predicting each
// output's mean scores 1.0 and the best linear fit about 0.2; the 3-neuron MLP measures
// 0.14-0.17 on seeds 1-4, so it must beat the linear fit and stay under 0.20.
TEST(Mlp, FitsSmoothPointingLikeMap) {
  const auto train = synthetic_set(391, 11), test = synthetic_set(100, 12);
  RidgeRegression linear({1e-9, true});
  linear.fit(train.inputs, train.targets);
  const double linear_error = relative_rmse(linear.predict(test.inputs), test.targets);
  Mlp mlp;
  mlp.fit(train.inputs, train.targets);
  const double error = relative_rmse(mlp.predict(test.inputs), test.targets);
  EXPECT_LT(error, 0.20);
  EXPECT_LT(error, linear_error);
  const auto& summary = mlp.training_summary();
  EXPECT_TRUE(summary.stabilised);
  EXPECT_FALSE(summary.diverged);
  EXPECT_LT(summary.training_mse, 0.1 * summary.mse_per_epoch.front());
  EXPECT_DOUBLE_EQ(summary.training_mse, summary.mse_per_epoch[static_cast<std::size_t>(summary.best_epoch)]);
}

TEST(Mlp, SameSeedGivesBitIdenticalPredictions) {
  const auto train = synthetic_set(120, 1), test = synthetic_set(30, 2);
  MlpConfig config;
  config.max_epochs = 3000;
  config.seed = 42;
  Mlp a(config), b(config);
  a.fit(train.inputs, train.targets);
  b.fit(train.inputs, train.targets);
  EXPECT_TRUE((a.predict(test.inputs).array() == b.predict(test.inputs).array()).all());
  config.seed = 43;
  Mlp c(config);
  c.fit(train.inputs, train.targets);
  EXPECT_FALSE((a.predict(test.inputs).array() == c.predict(test.inputs).array()).all());
}

// The documented reason for the batch-mean default: the summed gradient at the paper's
// rate is unstable on a 391-sample set. Training still returns the best weights it saw.
TEST(Mlp, SummedGradientAtPaperRateDivergesAndKeepsBestWeights) {
  const auto train = synthetic_set(391, 11);
  MlpConfig config;
  config.gradient = MlpGradient::batch_sum;
  Mlp mlp(config);
  mlp.fit(train.inputs, train.targets);
  EXPECT_TRUE(mlp.training_summary().diverged);
  EXPECT_TRUE(mlp.predict(train.inputs).allFinite());
}

TEST(Mlp, RejectsBadConfigByFieldName) {
  auto expect_field = [](MlpConfig c, const std::string& field) {
    try {
      c.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("MlpConfig." + field), std::string::npos) << e.what();
    }
  };
  MlpConfig c;
  EXPECT_NO_THROW(c.validate());
  c.hidden_neurons = 0;
  expect_field(c, "hidden_neurons");
  c = {};
  c.learning_rate = -0.1;
  expect_field(c, "learning_rate");
  c = {};
  c.max_epochs = 0;
  expect_field(c, "max_epochs");
  c = {};
  c.stop_window = 0;
  expect_field(c, "stop_window");
  c = {};
  c.stop_relative_decrease = NAN;
  expect_field(c, "stop_relative_decrease");
  c = {};
  c.input_lo = 1.0;
  expect_field(c, "input_lo");
  c = {};
  c.init_range = 0;
  expect_field(c, "init_range");
}

TEST(Mlp, RejectsNonFiniteTrainingDataNamingRowAndColumn) {
  auto train = synthetic_set(20, 3);
  train.targets(5, 6) = NAN;
  Mlp mlp;
  try {
    mlp.fit(train.inputs, train.targets);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("target row 5 column 6"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(mlp.fitted());
  EXPECT_THROW(mlp.predict(train.inputs), std::logic_error);
}

}  // namespace
}  // namespace eyehand::learner
