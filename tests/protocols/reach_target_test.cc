// Reaching on a rig that cannot place a target: the paper's way (the head fixates the
// hand at the target posture, the hand's image positions are the target, the head holds
// still) against the simulator's placed blue LED, with the same networks and targets.
#include "learner/hebbian_network.h"
#include "rig/load.h"
#include "tools/protocols/hand_eye_protocols.h"
#include "tools/protocols/hebbian_experiment.h"
#include "model/core/units.h"
#include "tests/assets.h"
#include "tests/protocols/reach_networks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

TEST(ReachTarget, RememberedHandReachesAsThePlacedLedDoes) {
  auto rig = rig::open_rig(test::kSimRig);
  rig->activate();
  HandEyeLoop loop(*rig, HebbianExperimentConfig::full().hand_eye);
  const test::ReachNetworks nets = test::train_reach_networks(loop);

  ReachProtocol protocol;
  protocol.tests = 4;
  protocol.target = ReachTarget::kPlacedLed;
  const auto placed = run_reaching(loop, nets.stage1, nets.stage2, protocol);
  protocol.target = ReachTarget::kRememberedHand;
  const auto remembered = run_reaching(loop, nets.stage1, nets.stage2, protocol);
  ASSERT_EQ(placed.size(), remembered.size());

  int placed_ok = 0, remembered_ok = 0;
  for (std::size_t k = 0; k < placed.size(); ++k) {
    // The same seed draws the same target postures; the hand arrives at each alike.
    EXPECT_LT((placed[k].target_joints - remembered[k].target_joints).cwiseAbs().maxCoeff(), 1.0 * kRadPerDeg) << k;
    EXPECT_TRUE(remembered[k].target_fixated) << "trial " << k;
    placed_ok += placed[k].success;
    remembered_ok += remembered[k].success;
    // Judged by the truth the remembered mode never uses: the joints reached.
    if (remembered[k].success) {
      EXPECT_LT((remembered[k].final_joints - remembered[k].target_joints).cwiseAbs().maxCoeff(), 3.0 * kRadPerDeg) << k;
    }
  }
  EXPECT_GE(placed_ok, 2) << "the trained networks should reach most targets";
  EXPECT_GE(remembered_ok, placed_ok - 1);
}

// A replayed rig has neither a target placer nor ground truth, as hardware does: the
// remembered way runs there and decides exactly as it did live (the mock rig, whose
// camera draws the hand LED where its toy arm puts it, recorded the live run), and asking
// for a placed LED is refused with the alternative named.
TEST(ReachTarget, ARigWithoutTargetPlacerReachesTheRememberedWay) {
  const fs::path dir = fs::temp_directory_path() / ("eyehand_reach_target_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // Untrained stand-ins: this test is about the target, not about the networks.
  const Eigen::MatrixXd sensory = Eigen::MatrixXd::Random(30, 3), motor = Eigen::MatrixXd::Random(30, 2);
  const auto range = learner::LinearScaler::from_range(Eigen::Vector2d::Constant(-1), Eigen::Vector2d::Constant(1));
  const auto net1 = learner::fit_hebbian(learner::HebbianConfig{}, sensory, motor, range);
  const auto net2 = learner::fit_hebbian(learner::HebbianConfig{}, Eigen::MatrixXd(sensory * 50), Eigen::MatrixXd(motor * 0.05), range);
  ReachProtocol protocol;
  protocol.tests = 2;

  std::vector<ReachTrial> live;
  {
    auto rig = rig::open_rig(std::string(EYEHAND_ASSETS_DIR) + "/rigs/mock.yaml");
    rig->record_to(dir);
    rig->activate();
    HandEyeLoop loop(*rig, HebbianExperimentConfig::full().hand_eye);
    protocol.target = ReachTarget::kRememberedHand;
    live = run_reaching(loop, net1, net2, protocol);
    rig->cleanup();
  }
  auto replay = rig::open_rig(dir.string());
  replay->activate();
  ASSERT_EQ(replay->target_placer(), nullptr);
  ASSERT_EQ(replay->ground_truth(), nullptr);
  HandEyeLoop loop(*replay, HebbianExperimentConfig::full().hand_eye);
  protocol.target = ReachTarget::kPlacedLed;
  EXPECT_THAT([&] { run_reaching(loop, net1, net2, protocol); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("remembered_hand")));
  protocol.target = ReachTarget::kAuto;
  const auto replayed = run_reaching(loop, net1, net2, protocol);
  ASSERT_EQ(replayed.size(), live.size());
  for (std::size_t k = 0; k < live.size(); ++k) {
    EXPECT_TRUE(live[k].target_fixated) << "the head fixates the hand at the target posture";
    EXPECT_EQ(replayed[k].target_fixated, live[k].target_fixated);
    EXPECT_EQ(replayed[k].target_joints, live[k].target_joints);
    EXPECT_EQ(replayed[k].stage1_joints, live[k].stage1_joints);
    EXPECT_EQ(replayed[k].final_joints, live[k].final_joints);
    EXPECT_EQ(replayed[k].pixel_history.size(), live[k].pixel_history.size());
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eyehand::protocols
