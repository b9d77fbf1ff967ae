// The first paper's protocols in the loop: the real simulator and renderer, headless,
// through the rig interface only (as on hardware).
#include "learner/hebbian_network.h"
#include "rig/load.h"
#include "tools/protocols/hand_eye_protocols.h"
#include "tools/protocols/hebbian_experiment.h"
#include "tools/protocols/metrics.h"
#include "model/core/units.h"
#include "tests/assets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <unistd.h>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;


HandEyeConfig rig_config() { return HebbianExperimentConfig::full().hand_eye; }

// A folder of the running test's own (its name and the process id in the folder name), removed
// when the test ends, passed or failed.
class TestFolder {
 public:
  TestFolder() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("eyehand_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TestFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TestFolder(const TestFolder&) = delete;
  TestFolder& operator=(const TestFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The best affine map from sensory to motor values in the least-squares sense, fitted on
// (sensory, motor) rows and applied to `query` rows.
Eigen::MatrixXd best_affine_map(const Eigen::MatrixXd& sensory, const Eigen::MatrixXd& motor, const Eigen::MatrixXd& query) {
  Eigen::MatrixXd design(sensory.rows(), sensory.cols() + 1);
  design << sensory, Eigen::VectorXd::Ones(sensory.rows());
  const Eigen::MatrixXd coefficients = design.colPivHouseholderQr().solve(motor);
  Eigen::MatrixXd q(query.rows(), query.cols() + 1);
  q << query, Eigen::VectorXd::Ones(query.rows());
  return q * coefficients;
}

TEST(Stage1InTheLoop, VergenceMatchesTheTrueRangeAndTheNetworkLearnsTheMap) {
  auto rig = rig::open_rig(test::kSimRig);
  rig->activate();
  HandEyeLoop loop(*rig, rig_config());
  Stage1Protocol protocol;
  protocol.training_samples = 1500;
  protocol.test_poses = 12;
  protocol.motion.speed0 = 15 * kRadPerDeg;  // a faster sweep covers the range in few samples
  protocol.motion.max_speed1 = 15 * kRadPerDeg;
  SampleSet as_read;
  const SampleSet train = collect_stage1_training(loop, protocol, {}, &as_read);
  ASSERT_EQ(train.size(), protocol.training_samples);

  // The paper's reading, the head as read, is the same ticks a tick behind: closer to the
  // previous tick's fixating posture than to this one's, and never far from either.
  ASSERT_EQ(as_read.size(), train.size());
  EXPECT_EQ(as_read.motor, train.motor);
  EXPECT_EQ(as_read.sensory.col(2), train.sensory.col(2)) << "the same vergence";
  double to_now = 0, to_previous = 0;
  int pairs = 0;
  for (int i = 1; i < train.size(); ++i) {
    if (std::abs(train.stamp_s[i] - train.stamp_s[i - 1] - 0.04) > 1e-6) continue;  // consecutive ticks only
    to_now += (as_read.sensory.row(i).head<2>() - train.sensory.row(i).head<2>()).norm();
    to_previous += (as_read.sensory.row(i).head<2>() - train.sensory.row(i - 1).head<2>()).norm();
    ++pairs;
  }
  ASSERT_GT(pairs, 500);
  EXPECT_LT(to_previous, to_now) << "the head lags the hand by about a tick";
  EXPECT_LT(to_now / pairs, 1.0 * kRadPerDeg) << "mean lag";

  // Independent check of the sensory signal: the vergence of the fixating posture against
  // the true distance from the cyclopean centre to the hand LED.
  const SampleSet test = collect_stage1_test(loop, protocol);
  ASSERT_GE(test.size(), 10);
  ASSERT_EQ(test.group.back(), protocol.test_poses - 1) << "the last pose must be the one the arm is at";
  Eigen::Vector3d led = Eigen::Vector3d::Zero(), eye = Eigen::Vector3d::Zero();
  ASSERT_TRUE(rig->ground_truth()->link_position("hand_led", led));
  ASSERT_TRUE(rig->ground_truth()->link_position("camera_optical_frame", eye));
  const double true_vergence = 2 * std::atan(0.12 / (2 * (led - eye).norm()));
  EXPECT_NEAR(test.sensory(test.size() - 1, 2), true_vergence, 0.02 * true_vergence);

  // A network trained on the samples maps fixating postures back to joints. Two references on
  // the same samples and poses, neither taken from the network's own output: the best affine
  // map (least squares on the training samples), which a working network may not lose to by
  // more than twice the motor code's resolution (measured on the default rig: 4.32 / 2.70 deg
  // against the map's 2.31 / 1.29 deg; the short sweep leaves gaps a global map bridges), and
  // the constant map to the training mean, which knows nothing of the image: a network that
  // learned anything beats it by far (half its error; a broken pipeline is off by tens of degrees).
  learner::HebbianConfig config;
  config.sigma = 0.05;
  const auto range = learner::LinearScaler::from_range(protocol.motion.lower, protocol.motion.upper);
  constexpr int kSeeds = 6;
  Eigen::MatrixXd error(kSeeds, 2);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    config.seed = seed;
    const auto network = learner::fit_hebbian(config, train.sensory, train.motor, range);
    error.row(seed - 1) = rmse(network.predict_rows(test.sensory), test.motor).transpose();
  }
  const Eigen::VectorXd affine = rmse(best_affine_map(train.sensory, train.motor, test.sensory), test.motor);
  const Eigen::MatrixXd training_mean = train.motor.colwise().mean().replicate(test.size(), 1);
  const Eigen::VectorXd constant = rmse(training_mean, test.motor);
  const Eigen::RowVectorXd mean = error.colwise().mean();
  const Eigen::RowVectorXd spread = error.colwise().maxCoeff() - error.colwise().minCoeff();
  std::printf("stage 1, %d samples: network RMSE %.2f / %.2f deg (seed spread %.2f / %.2f), best affine map %.2f / %.2f deg\n", protocol.training_samples,
              mean[0] / kRadPerDeg, mean[1] / kRadPerDeg, spread[0] / kRadPerDeg, spread[1] / kRadPerDeg, affine[0] / kRadPerDeg, affine[1] / kRadPerDeg);
  for (int j = 0; j < 2; ++j) {
    // Resolution: the read-out interpolates between motor neurons a tenth of the joint range
    // apart; a uniform error across one spacing has an RMSE of spacing / sqrt(12).
    const double resolution = (protocol.motion.upper[j] - protocol.motion.lower[j]) / 10.0 / std::sqrt(12.0);
    EXPECT_LT(error.col(j).maxCoeff(), affine[j] + 2.0 * resolution) << "joint " << j;
    EXPECT_LT(error.col(j).maxCoeff(), 0.5 * constant[j]) << "joint " << j << ": no better than the training mean";
  }
}

TEST(Stage2InTheLoop, ReplayOfARecordedRunTrainsBitIdenticalWeights) {
  const TestFolder folder;
  const fs::path recording = folder.path() / "recording";
  Stage2Protocol protocol;
  protocol.origins = 2;
  protocol.samples_per_origin = 30;
  protocol.settle_ticks = 60;

  SampleSet live;
  {
    auto rig = rig::open_rig(test::kSimRig);
    rig->record_to(recording);
    rig->activate();
    HandEyeLoop loop(*rig, rig_config());
    live = collect_stage2(loop, protocol);
    rig->cleanup();  // finishes the recording
  }
  ASSERT_GE(live.size(), 50);
  // Joint changes stay within the protocol's bound, and the hand's image moves.
  EXPECT_LE(live.motor.cwiseAbs().maxCoeff(), protocol.motion.max_offset + 0.5 * kRadPerDeg);
  EXPECT_GT(live.sensory.cwiseAbs().maxCoeff(), 5.0);

  auto replay = rig::open_rig(recording.string());
  replay->activate();
  HandEyeLoop loop(*replay, rig_config());
  const SampleSet replayed = collect_stage2(loop, protocol);
  ASSERT_EQ(replayed.size(), live.size());
  EXPECT_TRUE(replayed.sensory == live.sensory);
  EXPECT_TRUE(replayed.motor == live.motor);

  learner::HebbianConfig config;
  const auto range = learner::LinearScaler::from_range(Eigen::Vector2d::Constant(-6 * kRadPerDeg),
                                                       Eigen::Vector2d::Constant(6 * kRadPerDeg));
  const auto a = learner::fit_hebbian(config, live.sensory, live.motor, range);
  const auto b = learner::fit_hebbian(config, replayed.sensory, replayed.motor, range);
  EXPECT_TRUE(a.weights().dense() == b.weights().dense());
}

}  // namespace
}  // namespace eyehand::protocols
