// Velocity and effort commands beside position ones (JointCommand::velocity / effort): the
// simulated rig offers all three, since its plant takes torques; a group that offers only
// position refuses the others by name; reads say the period since the previous sample.
#include "tests/rig/backend_cases.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace eyehand::rig::testing {
namespace {

bool offers(const JointGroup& g, ControlMode mode) {
  const auto& modes = g.spec().control_modes;
  return std::find(modes.begin(), modes.end(), mode) != modes.end();
}

// A velocity command is a set point moving at that velocity: after t seconds the joint has
// gone v t (less the servo's lag), and moves at v.
TEST(CommandModes, TheSimulatorFollowsAVelocityAndReadsSayTheirPeriod) {
  Rig rig(config_from_text(sim_rig_yaml()));
  rig.activate();
  JointGroup& head = rig.head();
  ASSERT_TRUE(offers(head, ControlMode::kVelocity) && offers(head, ControlMode::kEffort));
  JointGroupState start, state;
  ASSERT_TRUE(head.read(start));
  const double v = 0.5;  // rad/s
  ASSERT_TRUE(head.write(JointCommand::velocity({v, 0.0})));
  EXPECT_EQ(head.active_mode(), ControlMode::kVelocity);
  const int ticks = 25;
  std::vector<double> pan;
  for (int t = 0; t < ticks; ++t) {
    ASSERT_TRUE(rig.step());
    ASSERT_TRUE(head.read(state));
    EXPECT_NEAR(state.period_s, rig.tick_seconds(), 1e-9) << "one sample per tick, tick " << t;
    pan.push_back(state.position[0]);
  }
  EXPECT_NEAR(state.position[0] - start.position[0], v * ticks * rig.tick_seconds(), 0.05);
  // Past the servo's first response the joint moves at v (the set point steps once a tick).
  EXPECT_NEAR((pan[ticks - 1] - pan[ticks - 11]) / (10 * rig.tick_seconds()), v, 0.02 * v);
  EXPECT_NEAR(state.position[1], start.position[1], 0.01) << "tilt commanded to stand still";
  // Back to position control: the steps start from where the joint is, no jump back.
  ASSERT_TRUE(head.write(JointCommand::position(state.position)));
  EXPECT_EQ(head.active_mode(), ControlMode::kPosition);
  EXPECT_EQ(head.last_command(), state.position);
}

// An effort replaces the servo's torque: on the pan axis (vertical, no gravity) the motion
// from rest is linear in the torque, so twice the torque goes twice as far. The pan is a
// group of its own, the tilt held by position beside it.
TEST(CommandModes, TheSimulatorAppliesEffortsInPlaceOfTheServo) {
  std::string yaml = sim_rig_yaml();
  const std::string head = "  head: {backend: sim}\n";
  ASSERT_NE(yaml.find(head), std::string::npos);
  yaml.replace(yaml.find(head), head.size(), "  head: {backend: sim, joints: [head_pan_joint]}\n  tilt: {backend: sim, kind: joint_group, joints: [head_tilt_joint]}\n");
  auto displacement = [&](double torque) {
    Rig rig(config_from_text(yaml));
    rig.activate();
    JointGroupState start, end;
    EXPECT_TRUE(rig.head().read(start));
    EXPECT_TRUE(rig.head().write(JointCommand::effort({torque})));
    for (int t = 0; t < 8; ++t) EXPECT_TRUE(rig.step());
    EXPECT_TRUE(rig.head().read(end));
    return end.position[0] - start.position[0];
  };
  const double one = displacement(0.01), two = displacement(0.02);
  EXPECT_GT(one, 1e-3) << "a positive torque turns the pan positive";
  EXPECT_NEAR(two / one, 2.0, 0.1);
  EXPECT_LT(displacement(-0.01), -1e-3);
}

TEST(CommandModes, AGroupThatOffersOnlyPositionRefusesTheOthersByName) {
  Rig rig(config_from_text(mock_rig_yaml()));
  rig.activate();
  const Status s = rig.head().write(JointCommand::velocity({0.1, 0.0}));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("does not offer control mode velocity"), std::string::npos) << s;
  EXPECT_EQ(rig.head().write(JointCommand::effort({0.1, 0.0})).code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace eyehand::rig::testing
