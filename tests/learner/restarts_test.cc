#include "learner/restarts.h"

#include "learner/elm.h"
#include "tests/learner/pointing_synthetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace eyehand::learner {
namespace {

using testing::synthetic_set;

TEST(Restarts, KeepsTheBestTrainingErrorAndReportsTheSpread) {
  const auto train = synthetic_set(200, 1);
  RestartConfig config;
  config.restarts = 12;
  config.base_seed = 5;
  int observed = 0;
  RestartResult result = train_with_restarts(
      factory_for<Elm>(ElmConfig{}), train.inputs, train.targets, config, {},
      [&](int index, std::uint64_t seed, const Regressor& model, double score) {
        EXPECT_EQ(index, observed++);
        EXPECT_EQ(seed, restart_seed(5, index));
        EXPECT_DOUBLE_EQ(score, rms_error(model.predict(train.inputs), train.targets));
      });
  const RestartSummary& s = result.summary;
  EXPECT_EQ(observed, 12);
  ASSERT_EQ(s.training_scores.size(), 12u);
  ASSERT_TRUE(result.best);
  EXPECT_EQ(result.best->name(), "elm");
  const auto min_it = std::min_element(s.training_scores.begin(), s.training_scores.end());
  EXPECT_EQ(s.best_index, min_it - s.training_scores.begin());
  EXPECT_EQ(s.min, *min_it);
  EXPECT_EQ(s.max, *std::max_element(s.training_scores.begin(), s.training_scores.end()));
  EXPECT_EQ(rms_error(result.best->predict(train.inputs), train.targets), s.min);
  EXPECT_LT(s.min, s.max);  // different seeds really give different networks
  double mean = 0;
  for (double v : s.training_scores) mean += v / 12;
  double var = 0;
  for (double v : s.training_scores) var += (v - mean) * (v - mean) / 11;
  EXPECT_NEAR(s.mean, mean, 1e-15);
  EXPECT_NEAR(s.variance, var, 1e-15);
  // The kept model is the one its seed gives.
  ElmConfig again;
  again.seed = s.seeds[static_cast<std::size_t>(s.best_index)];
  Elm rebuilt(again);
  rebuilt.fit(train.inputs, train.targets);
  EXPECT_TRUE((rebuilt.predict(train.inputs).array() == result.best->predict(train.inputs).array()).all());
}

TEST(Restarts, SeedsAreDistinctAndDeterministic) {
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 50; ++i) seen.insert(restart_seed(1, i));
  for (int i = 0; i < 50; ++i) seen.insert(restart_seed(2, i));
  EXPECT_EQ(seen.size(), 100u);
  EXPECT_EQ(restart_seed(1, 7), restart_seed(1, 7));
}

TEST(Restarts, UsesTheCallersScoreAndSkipsNonFiniteOnes) {
  const auto train = synthetic_set(100, 2);
  RestartConfig config;
  config.restarts = 6;
  int call = 0;
  // Scores 5, NaN, 3, NaN, 4, 9: best is restart 2; NaN counts as worst.
  const double scripted[] = {5, NAN, 3, NAN, 4, 9};
  auto score = [&](const Regressor&, const Eigen::MatrixXd&, const Eigen::MatrixXd&) { return scripted[call++]; };
  RestartResult result = train_with_restarts(factory_for<Elm>(ElmConfig{}), train.inputs, train.targets, config, score);
  EXPECT_EQ(result.summary.best_index, 2);
  EXPECT_EQ(result.summary.non_finite, 2);
  EXPECT_EQ(result.summary.min, 3);
  EXPECT_EQ(result.summary.max, 9);
  EXPECT_DOUBLE_EQ(result.summary.mean, 5.25);
  auto never_finite = [](const Regressor&, const Eigen::MatrixXd&, const Eigen::MatrixXd&) { return NAN; };
  EXPECT_THROW(train_with_restarts(factory_for<Elm>(ElmConfig{}), train.inputs, train.targets, config, never_finite),
               std::runtime_error);
}

TEST(Restarts, RejectsBadConfigByFieldName) {
  RestartConfig config;
  config.restarts = 0;
  try {
    config.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("RestartConfig.restarts"), std::string::npos) << e.what();
  }
  EXPECT_THROW(train_with_restarts({}, Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(3, 1), RestartConfig{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::learner
