#include "learner/elm.h"

#include "learner/intrinsic_plasticity.h"
#include "learner/ridge_regression.h"
#include "tests/learner/pointing_synthetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace eyehand::learner {
namespace {

using testing::relative_rmse;
using testing::synthetic_set;

// Noise-free targets: the test error is approximation error. The best linear fit scores
// about 0.2 (relative RMSE); the paper-configured ELM measures 0.137-0.147 on seeds 1-4,
// so it must beat the linear fit and stay under 0.17.
TEST(Elm, FitsSmoothPointingLikeMap) {
  const auto train = synthetic_set(391, 11), test = synthetic_set(100, 12);
  RidgeRegression linear({1e-9, true});
  linear.fit(train.inputs, train.targets);
  Elm elm;
  elm.fit(train.inputs, train.targets);
  const double error = relative_rmse(elm.predict(test.inputs), test.targets);
  EXPECT_LT(error, 0.17);
  EXPECT_LT(error, relative_rmse(linear.predict(test.inputs), test.targets));
}

TEST(Elm, IntrinsicPlasticityMovesMeanActivationsToTarget) {
  const auto train = synthetic_set(391, 21);
  ElmConfig config;
  config.intrinsic_plasticity = false;
  Elm plain(config);
  config.intrinsic_plasticity = true;
  Elm adapted(config);
  plain.fit(train.inputs, train.targets);
  adapted.fit(train.inputs, train.targets);
  // The input weights are drawn before IP, so both networks share them.
  ASSERT_TRUE((plain.input_weights().array() == adapted.input_weights().array()).all());
  const Eigen::VectorXd before = plain.hidden_activations(train.inputs).colwise().mean();
  const Eigen::VectorXd after = adapted.hidden_activations(train.inputs).colwise().mean();
  for (Eigen::Index i = 0; i < after.size(); ++i) {
    EXPECT_NEAR(after[i], 0.2, 0.05) << "neuron " << i;
    EXPECT_LT(std::abs(after[i] - 0.2), std::abs(before[i] - 0.2)) << "neuron " << i;
  }
}

// Batch IP on its own: for uniformly spread summed inputs, the fitted logistic's outputs have the
// target mean and the exponential's median mu ln 2.
TEST(IntrinsicPlasticity, OutputsFollowTheExponentialTarget) {
  std::mt19937_64 rng(5);
  Eigen::MatrixXd sums(2000, 3);
  for (Eigen::Index r = 0; r < sums.rows(); ++r)
    for (Eigen::Index c = 0; c < sums.cols(); ++c) sums(r, c) = uniform_between(rng, -2.0, 3.0) * (c + 1);
  IntrinsicPlasticityConfig config;
  const NeuronGains gains = fit_batch_intrinsic_plasticity(sums, config, rng);
  const Eigen::MatrixXd y = gains.activate(sums);
  for (Eigen::Index c = 0; c < y.cols(); ++c) {
    EXPECT_NEAR(y.col(c).mean(), 0.2, 0.05) << "neuron " << c;
    std::vector<double> v(y.col(c).data(), y.col(c).data() + y.rows());
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    EXPECT_NEAR(v[v.size() / 2], 0.2 * std::log(2.0), 0.04) << "neuron " << c;
    EXPECT_GT(gains.slope[c], 0) << "neuron " << c;
  }
  config.target_mean = 0.7;
  EXPECT_THROW(fit_batch_intrinsic_plasticity(sums, config, rng), std::invalid_argument);
}

TEST(Elm, InputWeightsAreSparseAndBounded) {
  std::mt19937_64 rng(3);
  const Eigen::MatrixXd w = random_sparse_weights(30, 4, 0.5, 0.5, rng);
  for (Eigen::Index r = 0; r < w.rows(); ++r) EXPECT_EQ((w.row(r).array() != 0).count(), 2) << "row " << r;
  EXPECT_LE(w.cwiseAbs().maxCoeff(), 0.5);
}

TEST(Elm, SameSeedGivesBitIdenticalPredictions) {
  const auto train = synthetic_set(200, 1), test = synthetic_set(50, 2);
  ElmConfig config;
  config.seed = 9;
  Elm a(config), b(config);
  a.fit(train.inputs, train.targets);
  b.fit(train.inputs, train.targets);
  EXPECT_TRUE((a.predict(test.inputs).array() == b.predict(test.inputs).array()).all());
  config.seed = 10;
  Elm c(config);
  c.fit(train.inputs, train.targets);
  EXPECT_FALSE((a.predict(test.inputs).array() == c.predict(test.inputs).array()).all());
}

TEST(Elm, RejectsBadConfigByFieldName) {
  auto expect_field = [](ElmConfig c, const std::string& field) {
    try {
      c.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  ElmConfig c;
  EXPECT_NO_THROW(c.validate());
  c.hidden_neurons = 0;
  expect_field(c, "ElmConfig.hidden_neurons");
  c = {};
  c.input_weight_density = 1.5;
  expect_field(c, "ElmConfig.input_weight_density");
  c = {};
  c.input_weight_range = 0;
  expect_field(c, "ElmConfig.input_weight_range");
  c = {};
  c.ip.target_mean = 0;
  expect_field(c, "ElmConfig.ip: IntrinsicPlasticityConfig.target_mean");
  c = {};
  c.readout.alpha = -1;
  expect_field(c, "ElmConfig.readout: RidgeConfig.alpha");
  c = {};
  c.input_hi = c.input_lo;
  expect_field(c, "ElmConfig.input_lo");
}

TEST(Elm, RejectsNonFiniteInputsNamingRowAndColumn) {
  auto train = synthetic_set(20, 3);
  Elm elm;
  elm.fit(train.inputs, train.targets);
  train.inputs(4, 1) = -INFINITY;
  try {
    elm.predict(train.inputs);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("input row 4 column 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eyehand::learner
