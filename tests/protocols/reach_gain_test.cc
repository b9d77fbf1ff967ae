// The damped stage-2 step: its gain scales the commanded change, the choice among
// candidates follows the stated rule, and on trained networks it approaches the target
// without the whole step's overshoot (pixel differences that alternate in sign).
#include "learner/hebbian_network.h"
#include "rig/load.h"
#include "tests/assets.h"
#include "tests/protocols/reach_networks.h"
#include "tools/protocols/hebbian_experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace eyehand::protocols {
namespace {

TEST(ReachGain, TheChoiceIsMostSuccessesThenTiesWithinAPixelToTheLargestGain) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(kReachGainTiePx, 1.0);
  EXPECT_EQ(best_reach_gain({{1.0, 8, 0.4}, {0.5, 9, 2.5}, {0.25, 9, 1.0}}), 0.25)
      << "most successes first; 2.5 px is no tie with 1.0 px";
  EXPECT_EQ(best_reach_gain({{1.0, 8, 0.4}, {0.5, 9, 2.0}, {0.25, 9, 1.0}}), 0.5) << "within 1 px: the larger gain";
  // The default rig's seed-1 measurement: all five at 10 of 10, 0.01 px apart.
  EXPECT_EQ(best_reach_gain({{1.0, 10, 0.70}, {0.75, 10, 0.69}, {0.5, 10, 0.71}, {0.35, 10, 0.70}, {0.25, 10, 0.70}}), 1.0)
      << "a tie goes to the paper's whole step";
  EXPECT_EQ(best_reach_gain({{0.5, 10, 1.5}, {0.75, 10, 0.4}, {1.0, 9, 0.2}}), 0.75);
  EXPECT_EQ(best_reach_gain({{1.0, 3, 1.0}, {0.5, 3, 1.0}}), 1.0);
  EXPECT_EQ(best_reach_gain({{1.0, 0, inf}, {0.5, 0, 3.0}}), 0.5) << "a gain that never saw the hand loses";
  EXPECT_EQ(best_reach_gain({{0.5, 0, inf}, {1.0, 0, inf}}), 1.0) << "none saw it: all tied";
  EXPECT_THROW(best_reach_gain({}), std::invalid_argument);
  ReachProtocol p;
  p.stage2_gain = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.stage2_gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(p.validate(), std::invalid_argument);
  HebbianExperimentConfig c = HebbianExperimentConfig::quick();
  c.reach_gains = {0.5, 1.5};
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

// Mean over trials of the final |pixel differences| (px).
double mean_final_px(const std::vector<ReachTrial>& trials) {
  double sum = 0;
  int n = 0;
  for (const ReachTrial& t : trials)
    if (t.final_pixels.allFinite()) {
      sum += t.final_pixels.norm();
      ++n;
    }
  return n ? sum / n : std::numeric_limits<double>::infinity();
}

// How often a pixel difference changes sign from one stage-2 tick to the next.
int sign_flips(const std::vector<ReachTrial>& trials) {
  int flips = 0;
  for (const ReachTrial& t : trials)
    for (std::size_t k = 1; k < t.pixel_history.size(); ++k)
      for (int c = 0; c < 3; ++c) flips += t.pixel_history[k][c] * t.pixel_history[k - 1][c] < 0;
  return flips;
}

TEST(ReachGain, ADampedStepApproachesWithoutTheWholeStepsOvershoot) {
  auto rig = rig::open_rig(test::kSimRig);
  rig->activate();
  HandEyeLoop loop(*rig, HebbianExperimentConfig::full().hand_eye);
  const test::ReachNetworks nets = test::train_reach_networks(loop);
  ReachProtocol protocol;
  protocol.tests = 6;
  const auto whole = run_reaching(loop, nets.stage1, nets.stage2, protocol);
  protocol.stage2_gain = 0.5;
  const auto damped = run_reaching(loop, nets.stage1, nets.stage2, protocol);
  int whole_ok = 0, damped_ok = 0;
  for (std::size_t k = 0; k < whole.size(); ++k) {
    whole_ok += whole[k].success;
    damped_ok += damped[k].success;
    EXPECT_LT((whole[k].target_joints - damped[k].target_joints).cwiseAbs().maxCoeff(), 1e-3) << "the same targets";
  }
  EXPECT_GE(damped_ok, whole_ok);
  // Both settle where stage 2's own prediction vanishes (about 4 px for these small
  // networks): no gain moves that point, so the final differences are not compared here.
  EXPECT_TRUE(std::isfinite(mean_final_px(damped)));
  EXPECT_LT(sign_flips(damped), sign_flips(whole)) << "the whole step overshoots: its differences alternate in sign";

  // The choice never reads a test target: given the test draw it refuses, naming itself,
  // before the rig moves.
  try {
    measure_reach_gains(loop, nets.stage1, nets.stage2, reach_test_protocol(protocol), {1.0, 0.5});
    FAIL() << "the reaching-gain selection must refuse the test targets";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reaching-gain selection"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test draw"), std::string::npos) << e.what();
  }
  EXPECT_THROW(measure_reach_gains(loop, nets.stage1, nets.stage2, protocol, {1.0}), std::invalid_argument)
      << "a training seed is no validation draw either";
  // The choice on validation targets: one row per candidate, in order.
  const auto measured = measure_reach_gains(loop, nets.stage1, nets.stage2, reach_validation_protocol(protocol, 2), {1.0, 0.5});
  ASSERT_EQ(measured.size(), 2u);
  EXPECT_EQ(measured[0].gain, 1.0);
  EXPECT_EQ(measured[1].gain, 0.5);
  for (const auto& g : measured) EXPECT_LE(g.successes, 2);
}

}  // namespace
}  // namespace eyehand::protocols
