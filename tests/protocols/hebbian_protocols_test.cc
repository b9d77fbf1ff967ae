// The first paper's protocols in the loop: the real simulator and renderer, headless,
// through the rig interface only (as on hardware).
#include "learner/hebbian_network.h"
#include "rig/load.h"
#include "tools/protocols/hand_eye_protocols.h"
#include "tools/protocols/hebbian_experiment.h"
#include "tools/protocols/metrics.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

const std::string kRig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml";

HandEyeConfig rig_config() { return HebbianExperimentConfig::full().hand_eye; }

TEST(Stage1InTheLoop, VergenceMatchesTheTrueRangeAndTheNetworkLearnsTheMap) {
  auto rig = rig::open_rig(kRig);
  rig->activate();
  HandEyeLoop loop(*rig, rig_config());
  Stage1Protocol protocol;
  protocol.training_samples = 600;
  protocol.test_poses = 12;
  protocol.motion.speed0 = 15 * kDeg;  // a faster sweep covers the range in few samples
  protocol.motion.max_speed1 = 15 * kDeg;
  const SampleSet train = collect_stage1_training(loop, protocol);
  ASSERT_EQ(train.size(), protocol.training_samples);

  // Independent check of the sensory signal: the vergence of the fixating posture against
  // the true distance from the cyclopean centre to the hand LED.
  const SampleSet test = collect_stage1_test(loop, protocol);
  ASSERT_GE(test.size(), 10);
  ASSERT_EQ(test.group.back(), protocol.test_poses - 1) << "the last pose must be the one the arm is at";
  Eigen::Vector3d led, eye;
  ASSERT_TRUE(rig->ground_truth()->link_position("hand_led", led));
  ASSERT_TRUE(rig->ground_truth()->link_position("camera_optical_frame", eye));
  const double true_vergence = 2 * std::atan(0.12 / (2 * (led - eye).norm()));
  EXPECT_NEAR(test.sensory(test.size() - 1, 2), true_vergence, 0.02 * true_vergence);

  // A network trained on the samples maps fixating postures back to joints. With 600
  // samples the bound is loose (the paper's 7,000 reach ~3 deg); a broken pipeline is off
  // by tens of degrees.
  learner::HebbianConfig config;
  config.sigma = 0.05;
  const auto network = learner::fit_hebbian(config, train.sensory, train.motor,
                                            learner::LinearScaler::from_range(protocol.motion.lower, protocol.motion.upper));
  const Eigen::VectorXd error = rmse(network.predict_rows(test.sensory), test.motor);
  EXPECT_LT(error[0], 8 * kDeg);
  EXPECT_LT(error[1], 8 * kDeg);
}

TEST(Stage2InTheLoop, ReplayOfARecordedRunTrainsBitIdenticalWeights) {
  const fs::path recording = fs::temp_directory_path() / "eyehand_stage2_recording";
  fs::remove_all(recording);
  Stage2Protocol protocol;
  protocol.origins = 2;
  protocol.samples_per_origin = 30;
  protocol.settle_ticks = 60;

  SampleSet live;
  {
    auto rig = rig::open_rig(kRig);
    rig->record_to(recording);
    rig->activate();
    HandEyeLoop loop(*rig, rig_config());
    live = collect_stage2(loop, protocol);
    rig->cleanup();  // finishes the recording
  }
  ASSERT_GE(live.size(), 50);
  // Joint changes stay within the protocol's bound, and the hand's image moves.
  EXPECT_LE(live.motor.cwiseAbs().maxCoeff(), protocol.motion.max_offset + 0.5 * kDeg);
  EXPECT_GT(live.sensory.cwiseAbs().maxCoeff(), 5.0);

  auto replay = rig::open_rig(recording.string());
  replay->activate();
  HandEyeLoop loop(*replay, rig_config());
  const SampleSet replayed = collect_stage2(loop, protocol);
  ASSERT_EQ(replayed.size(), live.size());
  EXPECT_TRUE(replayed.sensory == live.sensory);
  EXPECT_TRUE(replayed.motor == live.motor);

  learner::HebbianConfig config;
  const auto range = learner::LinearScaler::from_range(Eigen::Vector2d::Constant(-6 * kDeg),
                                                       Eigen::Vector2d::Constant(6 * kDeg));
  const auto a = learner::fit_hebbian(config, live.sensory, live.motor, range);
  const auto b = learner::fit_hebbian(config, replayed.sensory, replayed.motor, range);
  EXPECT_TRUE(a.weights().dense() == b.weights().dense());
  fs::remove_all(recording);
}

}  // namespace
}  // namespace eyehand::protocols
