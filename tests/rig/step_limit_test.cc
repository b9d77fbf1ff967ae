// The step limit every joint group applies to what it sends (JointGroup::write and
// advance_tick), on a group that records what reaches the backend, and on rigs: the
// limit's sources (rig file, model, backend) and a mock rig whose joints are
// commanded to jump.
#include "tests/rig/rig_test_support.h"

#include "model/robot_model.h"
#include "rig/joint_group.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace eyehand::rig {
namespace {

using ::testing::HasSubstr;
using testing::config_from_text;

// Two joints at rest at 0; every do_write is kept, as a device would receive it.
class RecordingGroup : public JointGroup {
 public:
  RecordingGroup() : JointGroup("recording") {}
  std::vector<std::vector<double>> sent;

 protected:
  void do_configure() override {
    JointGroupSpec s;
    s.joints = {{"a", JointKind::kRevolute, -3, 3, 0, 0}, {"b", JointKind::kPrismatic, -1, 1, 0, 0}};
    set_spec(s);
  }
  Status do_read(JointGroupState& st) override {
    st.position = sent.empty() ? std::vector<double>{0, 0} : sent.back();
    st.velocity = {0, 0};
    st.effort = {0, 0};
    st.stamp = {0, ClockDomain::kHostSteady, 1, ""};
    return Status::ok();
  }
  Status do_write(const std::vector<double>& q) override {
    sent.push_back(q);
    return Status::ok();
  }
};

constexpr double kTick = 0.04;

TEST(StepLimit, AJumpReachesTheBackendAsStepsOfMaxVelocityTimesTick) {
  RecordingGroup g;
  g.configure();
  g.limit_steps({1.0, 0.1}, kTick);  // 0.04 rad and 0.004 m per tick
  g.activate();
  g.sent.clear();
  ASSERT_TRUE(g.write(JointCommand::position({1.0, -0.01})));
  ASSERT_EQ(g.sent.size(), 1u);
  EXPECT_DOUBLE_EQ(g.sent[0][0], 0.04);
  EXPECT_DOUBLE_EQ(g.sent[0][1], -0.004);
  EXPECT_EQ(g.goal(), (std::vector<double>{1.0, -0.01}));
  EXPECT_EQ(g.last_command(), g.sent[0]);
  // Ticks without a new write carry the set point on to the goal, one step each.
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(g.advance_tick());
  for (std::size_t k = 1; k < g.sent.size(); ++k) {
    EXPECT_LE(std::abs(g.sent[k][0] - g.sent[k - 1][0]), 0.04 + 1e-12) << k;
    EXPECT_LE(std::abs(g.sent[k][1] - g.sent[k - 1][1]), 0.004 + 1e-12) << k;
  }
  // 1 rad at 0.04 per tick: the first write and 24 ticks, then nothing more is sent.
  EXPECT_EQ(g.sent.size(), 25u);
  EXPECT_EQ(g.sent.back(), (std::vector<double>{1.0, -0.01}));
}

TEST(StepLimit, SeveralWritesInOneTickMoveTheSetPointOneStepAtMost) {
  RecordingGroup g;
  g.configure();
  g.limit_steps({1.0, 1.0}, kTick);
  g.activate();
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(g.write(JointCommand::position({2.0, 0.0})));
  EXPECT_DOUBLE_EQ(g.last_command()[0], 0.04);
  ASSERT_TRUE(g.advance_tick());  // the tick the set point was in force for
  ASSERT_TRUE(g.write(JointCommand::position({-2.0, 0.0})));  // reversing: one step back from 0.04
  EXPECT_NEAR(g.last_command()[0], 0.0, 1e-15);
}

TEST(StepLimit, WithoutALimitTheTargetIsSentWhole) {
  RecordingGroup g;
  g.configure();
  g.activate();
  ASSERT_TRUE(g.write(JointCommand::position({2.5, 0.5})));
  EXPECT_EQ(g.last_command(), (std::vector<double>{2.5, 0.5}));
}

TEST(StepLimit, BadLimitsAreRefusedNamingTheJoint) {
  RecordingGroup g;
  g.configure();
  EXPECT_THAT([&] { g.limit_steps({1.0}, kTick); }, ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("1 velocity limits for 2")));
  EXPECT_THAT([&] { g.limit_steps({1.0, 0.0}, kTick); }, ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("joint 'b'")));
  EXPECT_THAT([&] { g.limit_steps({1.0, NAN}, kTick); }, ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("joint 'b'")));
  EXPECT_THROW(g.limit_steps({1.0, 1.0}, 0.0), std::invalid_argument);
}

std::string mock_rig(const std::string& arm_extra, const std::string& top = "") {
  return "name: limits\ntick: 0.04\n" + top +
         "components:\n  arm:\n    backend: mock\n    time_constant: 0.0\n" + arm_extra + "  head: {backend: mock}\n";
}

TEST(StepLimit, TheRigFileGivesOneLimitOrOnePerJoint) {
  Rig one(config_from_text(mock_rig("    max_velocity: 0.5\n")));
  one.configure();
  EXPECT_EQ(one.arm().step_velocity_limit(), std::vector<double>(7, 0.5));
  // The head has no key and the mock rig no model: the backend's declared limit.
  for (std::size_t i = 0; i < one.head().spec().size(); ++i) {
    EXPECT_EQ(one.head().step_velocity_limit()[i], one.head().spec().joints[i].max_velocity);
  }
  Rig per_joint(config_from_text(mock_rig("    max_velocity: {arm_joint_2: 0.25}\n")));
  per_joint.configure();
  EXPECT_EQ(per_joint.arm().step_velocity_limit()[1], 0.25);
  EXPECT_EQ(per_joint.arm().step_velocity_limit()[0], per_joint.arm().spec().joints[0].max_velocity);
}

TEST(StepLimit, TheModelsVelocityLimitsApplyOnAnyBackend) {
  const std::string urdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";
  model::ModelLoadOptions light;
  light.load_meshes = false;
  const model::RobotModel robot = model::load_urdf(urdf, light);
  Rig rig(config_from_text(mock_rig("", "model: \"" + urdf + "\"\n")));
  rig.configure();
  const JointGroupSpec& spec = rig.arm().spec();
  for (std::size_t i = 0; i < spec.size(); ++i) {
    EXPECT_EQ(rig.arm().step_velocity_limit()[i], robot.joint(spec.joints[i].name).velocity) << spec.joints[i].name;
  }
}

TEST(StepLimit, BadRigFileLimitsNameTheKey) {
  for (const std::string& bad : {std::string("    max_velocity: 0\n"), std::string("    max_velocity: fast\n"),
                                 std::string("    max_velocity: {arm_joint_2: -1}\n")}) {
    Rig rig(config_from_text(mock_rig(bad)));
    EXPECT_THAT([&] { rig.configure(); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("components.arm.max_velocity"))) << bad;
    EXPECT_EQ(rig.lifecycle_state(), LifecycleState::kUnconfigured);
  }
  Rig unknown(config_from_text(mock_rig("    max_velocity: {elbow: 1.0}\n")));
  EXPECT_THAT([&] { unknown.configure(); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("no joint 'elbow'")));
}

// The mock follows its set point exactly (time_constant 0): what it measures is what
// it was sent, so a jump in the command would be a jump in the state.
TEST(StepLimit, AMockArmCommandedToJumpMovesAtTheLimit) {
  Rig rig(config_from_text(mock_rig("    max_velocity: 0.5\n")));
  rig.activate();
  JointGroup& arm = rig.arm();
  std::vector<double> far = arm.last_command();
  const double start = far[0];
  far[0] = arm.spec().joints[0].upper;
  ASSERT_TRUE(arm.write(JointCommand::position(far)));  // written once, as the protocols do
  JointGroupState before, after;
  ASSERT_TRUE(arm.read(before));
  const double step = 0.5 * kTick;
  const int ticks = static_cast<int>(std::ceil((far[0] - start) / step)) + 2;
  for (int k = 0; k < ticks; ++k) {
    ASSERT_TRUE(rig.step());
    ASSERT_TRUE(arm.read(after));
    EXPECT_LE(std::abs(after.position[0] - before.position[0]), step + 1e-9) << "tick " << k;
    before = after;
  }
  EXPECT_NEAR(after.position[0], far[0], 1e-9) << "the set point goes on to the goal";
}

}  // namespace
}  // namespace eyehand::rig
