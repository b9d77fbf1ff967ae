// Small but working stage-1 and stage-2 networks, trained in the loop on the simulated
// rig: what the reaching tests reach with.
#pragma once

#include "learner/hebbian_network.h"
#include "model/core/units.h"
#include "tools/protocols/hand_eye_protocols.h"

namespace eyehand::test {

struct ReachNetworks {
  learner::HebbianNetwork stage1, stage2;
};

inline ReachNetworks train_reach_networks(protocols::HandEyeLoop& loop) {
  using namespace protocols;
  Stage1Protocol s1;
  s1.training_samples = 1500;
  s1.motion.speed0 = 15 * kRadPerDeg;
  s1.motion.max_speed1 = 15 * kRadPerDeg;
  const SampleSet a = collect_stage1_training(loop, s1);
  Stage2Protocol s2;
  s2.origins = 8;
  s2.samples_per_origin = 60;
  const SampleSet b = collect_stage2(loop, s2);
  learner::HebbianConfig c1;
  c1.sigma = 0.05;
  learner::HebbianConfig c2;
  const auto range2 = learner::LinearScaler::from_range(Eigen::Vector2d::Constant(-s2.motion.max_offset),
                                                        Eigen::Vector2d::Constant(s2.motion.max_offset));
  return {learner::fit_hebbian(c1, a.sensory, a.motor, learner::LinearScaler::from_range(s1.motion.lower, s1.motion.upper)),
          learner::fit_hebbian(c2, b.sensory, b.motor, range2)};
}

}  // namespace eyehand::test
