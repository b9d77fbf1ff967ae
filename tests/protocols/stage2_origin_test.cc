// Stage 2 scored one origin at a time: rows split by origin, each origin's RMSE and wrong
// direction computed from its own rows only (checked against sums by hand); and stage 2's
// samples given the arm's posture at their origin (ours); and the network scored on its
// own training samples, as the paper's text defines the wrong-direction ratio.
#include "tools/protocols/hebbian_experiment.h"

#include <gtest/gtest.h>

#include <cmath>

namespace eyehand::protocols {
namespace {

TEST(Stage2PerOrigin, EachOriginIsScoredOnItsOwnRows) {
  SampleSet test;
  test.origins = {{0.1, 0.2}, {-0.3, 0.4}};
  // Origin 0: errors (0.01, 0) and (0.03, 0); origin 1: one sample, error (0, -0.02), and
  // its predicted change goes the wrong way on joint 1 (actual +0.02, predicted 0).
  test.add({0, 0, 0}, {0.02, 0.0}, 0.0, 0);
  test.add({0, 0, 0}, {0.02, 0.0}, 0.04, 0);
  test.add({0, 0, 0}, {0.0, 0.02}, 0.08, 1);
  test.shrink();
  Eigen::MatrixXd predicted(3, 2);
  predicted << 0.03, 0.0, 0.05, 0.0, 0.0, -0.0;
  predicted(2, 1) = -0.001;
  const auto origins = per_origin(test, predicted, kWrongDirectionThresholdRad);
  ASSERT_EQ(origins.size(), 2u);
  EXPECT_EQ(origins[0].samples, 2);
  EXPECT_EQ(origins[0].joints, Eigen::Vector2d(0.1, 0.2));
  EXPECT_NEAR(origins[0].rmse[0], std::sqrt((0.01 * 0.01 + 0.03 * 0.03) / 2), 1e-15);
  EXPECT_NEAR(origins[0].rmse[1], 0.0, 1e-15);
  EXPECT_EQ(origins[1].samples, 1);
  EXPECT_NEAR(origins[1].rmse[1], 0.021, 1e-15);
  EXPECT_EQ(origins[1].wrong_direction[1], 1.0);
  EXPECT_EQ(origins[0].wrong_direction[0], 0.0);
  EXPECT_THROW(per_origin(test, Eigen::MatrixXd(2, 2), kWrongDirectionThresholdRad), std::invalid_argument);
}

// Each sample gets its own origin's posture, after the unchanged pixel differences; a
// sample of an origin the set does not hold is named.
TEST(Stage2WithOriginPosture, EachSampleCarriesItsOriginsJoints) {
  SampleSet s;
  s.sensory_names = {"dy_px", "dx_left_px", "dx_right_px"};
  s.origins = {{0.1, 0.2}, {-0.3, 0.4}};
  s.add({1, 2, 3}, {0.02, 0.0}, 0.0, 1);
  s.add({4, 5, 6}, {0.0, 0.01}, 0.04, 0);
  s.shrink();
  const SampleSet c = with_origin_posture(s);
  ASSERT_EQ(c.sensory.cols(), 5);
  EXPECT_EQ(c.sensory.row(0), (Eigen::RowVectorXd(5) << 1, 2, 3, -0.3, 0.4).finished());
  EXPECT_EQ(c.sensory.row(1), (Eigen::RowVectorXd(5) << 4, 5, 6, 0.1, 0.2).finished());
  EXPECT_EQ(c.motor, s.motor);
  EXPECT_EQ(c.group, s.group);
  EXPECT_EQ(c.sensory_names.back(), "origin_joint1_rad");
  s.group[1] = 2;
  try {
    (void)with_origin_posture(s);
    ADD_FAILURE() << "origin 2 of 2 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1 belongs to origin 2 of 2"), std::string::npos) << e.what();
  }
}

// A network trained on one set and tested on another: the training scores are those of
// its predictions on the training rows (counted here by hand), not the test's.
TEST(Stage2OnTraining, ScoresTheSamplesTheNetworkWasTrainedOn) {
  auto make = [](int n, double phase) {
    SampleSet s;
    s.sensory_names = {"dy_px", "dx_left_px", "dx_right_px"};
    for (int i = 0; i < n; ++i) {
      const double a = std::sin(0.7 * i + phase), b = std::cos(1.3 * i + phase);
      const Eigen::Vector2d motor(0.08 * a, 0.08 * b);  // within +-6 deg
      s.add({40 * a + 10 * b, 30 * b, 35 * a}, motor, 0.04 * i, 0);
    }
    s.shrink();
    return s;
  };
  const SampleSet train = make(300, 0.0), test = make(80, 0.35);
  learner::HebbianConfig config;
  config.neurons_per_dim = 6;
  AllocationResult r = train_allocation(train, config, learner::Allocation::histogram_equalised, false, {},
                                        learner::LinearScaler::from_range(Eigen::Vector2d::Constant(-0.105),
                                                                          Eigen::Vector2d::Constant(0.105)));
  evaluate_allocation(r, test, kWrongDirectionThresholdRad);
  evaluate_on_training(r, train, kWrongDirectionThresholdRad);
  const Eigen::MatrixXd p = r.network->predict_rows(train.sensory);
  for (int j = 0; j < 2; ++j) {
    double sq = 0;
    int wrong = 0;
    for (int i = 0; i < train.size(); ++i) {
      const double actual = train.motor(i, j), predicted = p(i, j);
      sq += (predicted - actual) * (predicted - actual);
      if (std::abs(actual) > kWrongDirectionThresholdRad && predicted * actual < 0) ++wrong;
    }
    EXPECT_NEAR(r.train_rmse[j], std::sqrt(sq / train.size()), 1e-12) << "joint " << j;
    EXPECT_DOUBLE_EQ(r.train_wrong_direction[j], static_cast<double>(wrong) / train.size()) << "joint " << j;
    EXPECT_NE(r.train_rmse[j], r.rmse[j]) << "joint " << j << ": the test's score, not the training samples'";
  }
  EXPECT_EQ(r.predicted.rows(), test.size());  // the test predictions are left as they were
}

}  // namespace
}  // namespace eyehand::protocols
