// The JointGroup, StereoCamera and lifecycle contracts, run against every backend.
// The suites take each backend's declared joint groups (BackendCase::groups), so a
// driver author adds one case and runs them unchanged.
#include "tests/rig/backend_cases.h"

#include <cmath>
#include <limits>
#include <set>

namespace eyehand::rig::testing {
namespace {

class BackendTest : public ::testing::TestWithParam<BackendCase> {
 protected:
  void SetUp() override {
    rig_ = std::make_unique<Rig>(GetParam().make());
    rig_->configure();
  }
  // The first declared group, and the one the motion tests command.
  JointGroup& first() { return rig_->joint_group(GetParam().groups.front().first); }
  JointGroup& mover() { return rig_->joint_group(GetParam().moving_group); }
  std::unique_ptr<Rig> rig_;
};

// ---------------------------------------------------------------- JointGroup
using JointGroupContract = BackendTest;

TEST_P(JointGroupContract, SpecHasNamedJointsWithOrderedLimits) {
  ASSERT_FALSE(rig_->joint_group_names().empty());
  EXPECT_EQ(rig_->joint_group_names().size(), GetParam().groups.size());
  for (const auto& [name, size] : GetParam().groups) {
    ASSERT_TRUE(rig_->has_joint_group(name)) << name;
    if (size > 0) {
      EXPECT_EQ(rig_->joint_group(name).spec().size(), size) << name;
    }
    const JointGroupSpec& spec = rig_->joint_group(name).spec();
    ASSERT_GT(spec.size(), 0u) << name;
    std::set<std::string> names;
    for (const auto& j : spec.joints) {
      EXPECT_TRUE(names.insert(j.name).second) << "duplicate joint " << j.name;
      EXPECT_LE(j.lower, j.upper) << j.name;
    }
    EXPECT_EQ(spec.index(spec.joints.back().name), spec.size() - 1);
    EXPECT_THROW(spec.index("no_such_joint"), std::out_of_range);
  }
}

TEST_P(JointGroupContract, ReadGivesSizedStampedState) {
  for (const auto& name : rig_->joint_group_names()) {
    JointGroupState s;
    ASSERT_TRUE(rig_->joint_group(name).read(s)) << name;
    const std::size_t n = rig_->joint_group(name).spec().size();
    EXPECT_EQ(s.position.size(), n);
    EXPECT_EQ(s.velocity.size(), n);
    EXPECT_EQ(s.effort.size(), n);
    for (double x : s.position) EXPECT_TRUE(std::isfinite(x));
  }
}

TEST_P(JointGroupContract, WriteBeforeActivateIsRefused) {
  JointGroup& arm = first();
  const Status s = arm.write(JointCommand::position(std::vector<double>(arm.spec().size(), 0.0)));
  EXPECT_EQ(s.code(), StatusCode::kNotActive) << s;
}

TEST_P(JointGroupContract, ActivateHoldsTheMeasuredPosition) {
  rig_->activate();
  for (const auto& name : rig_->joint_group_names()) {
    JointGroup& g = rig_->joint_group(name);
    JointGroupState s;
    ASSERT_TRUE(g.read(s));
    ASSERT_EQ(g.last_command().size(), s.position.size());
    for (std::size_t i = 0; i < s.position.size(); ++i) {
      EXPECT_NEAR(g.last_command()[i], s.position[i], 1e-9) << name << " joint " << i;
    }
  }
  // Holding: one tick later nothing has moved (beyond what the hold controller allows).
  if (!GetParam().follows_commands) return;
  JointGroupState before, after;
  ASSERT_TRUE(first().read(before));
  ASSERT_TRUE(rig_->step());
  ASSERT_TRUE(first().read(after));
  for (std::size_t i = 0; i < before.position.size(); ++i) EXPECT_NEAR(after.position[i], before.position[i], 2e-3);
}

TEST_P(JointGroupContract, NanAndInfCommandsAreRejectedNamingTheJoint) {
  rig_->activate();
  JointGroup& arm = first();
  const std::vector<double> held = arm.last_command();
  const std::size_t k = std::min<std::size_t>(2, held.size() - 1);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    std::vector<double> q = held;
    q[k] = bad;
    const Status s = arm.write(JointCommand::position(q));
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
    EXPECT_NE(s.message().find(arm.spec().joints[k].name), std::string::npos) << s;
    EXPECT_NE(s.message().find(std::isnan(bad) ? "nan" : "inf"), std::string::npos) << s;
    EXPECT_EQ(arm.last_command(), held) << "a rejected command must not be applied";
  }
}

TEST_P(JointGroupContract, WrongSizeCommandIsRejected) {
  rig_->activate();
  JointGroup& head = mover();
  const std::vector<double> held = head.last_command();
  const std::size_t n = held.size();
  const Status s = head.write(JointCommand::position(std::vector<double>(n + 1, 0.1)));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("takes " + std::to_string(n) + " values, got " + std::to_string(n + 1)), std::string::npos) << s;
  EXPECT_EQ(head.last_command(), held);
}

TEST_P(JointGroupContract, TargetsOutsideLimitsAreClamped) {
  rig_->activate();
  JointGroup& head = mover();
  const auto& spec = head.spec();
  std::vector<double> q = head.last_command();
  q.front() = spec.joints.front().upper + 1.0;
  q.back() = spec.joints.back().lower - 1.0;
  ASSERT_TRUE(head.write(JointCommand::position(q)));
  EXPECT_EQ(head.goal().front(), spec.joints.front().upper);
  EXPECT_EQ(head.goal().back(), spec.joints.back().lower);
}

// Whatever the backend, a jump reaches it as steps of at most its velocity limit x
// tick, one per tick, and the set point goes on to the goal without further writes.
TEST_P(JointGroupContract, AJumpIsSentAsStepsOfTheVelocityLimit) {
  rig_->activate();
  JointGroup& g = mover();
  const auto& joint = g.spec().joints[0];
  ASSERT_EQ(g.step_velocity_limit().size(), g.spec().size());
  const double step = g.step_velocity_limit()[0] * rig_->tick_seconds();
  std::vector<double> q = g.last_command();
  const double start = q[0];
  q[0] = start - joint.lower > joint.upper - start ? joint.lower : joint.upper;  // the far limit
  ASSERT_GT(std::abs(q[0] - start), 3 * step) << "the test needs a jump of several steps";
  ASSERT_TRUE(g.write(JointCommand::position(q)));
  double previous = start;
  for (int t = 0; t < 3; ++t) {
    ASSERT_TRUE(rig_->step());
    // The set point this tick ran with (step() moves it on before the backends step).
    EXPECT_NEAR(std::abs(g.last_command()[0] - previous), step, 1e-9) << "tick " << t;
    previous = g.last_command()[0];
  }
  EXPECT_EQ(g.goal()[0], q[0]);
}

TEST_P(JointGroupContract, CommandedJointsMoveTowardsTheTarget) {
  rig_->activate();
  JointGroup& head = mover();
  JointGroupState start;
  ASSERT_TRUE(head.read(start));
  std::vector<double> target = start.position;
  const auto& pan = head.spec().joints[0];
  target[0] = std::clamp(start.position[0] + 0.2, pan.lower, pan.upper);
  ASSERT_TRUE(head.write(JointCommand::position(target)));
  std::uint64_t last_sequence = start.stamp.sequence;
  for (int t = 0; t < 25; ++t) {
    ASSERT_TRUE(rig_->step());
    JointGroupState s;
    ASSERT_TRUE(head.read(s));
    EXPECT_GT(s.stamp.sequence, last_sequence) << "every tick brings a new sample";
    last_sequence = s.stamp.sequence;
  }
  JointGroupState end;
  ASSERT_TRUE(head.read(end));
  if (GetParam().follows_commands) {
    EXPECT_NEAR(end.position[0], target[0], 0.02) << "pan should reach its target within 1 s";
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, JointGroupContract, ::testing::ValuesIn(all_backend_cases()), case_name);

// -------------------------------------------------------------- StereoCamera
using StereoCameraContract = BackendTest;

TEST_P(StereoCameraContract, SpecIsValidWithBaseline) {
  ASSERT_TRUE(rig_->has_stereo()) << "a camera case must declare a stereo camera";
  const StereoSpec& spec = rig_->stereo().spec();
  EXPECT_NO_THROW(spec.validate());
  EXPECT_GT(spec.baseline_m, 0.05);
  EXPECT_LT(spec.baseline_m, 0.5);
}

TEST_P(StereoCameraContract, FramesHaveTheSpecSizeAndOneStampWithTheJoints) {
  ASSERT_TRUE(rig_->has_stereo()) << "a camera case must declare a stereo camera";
  rig_->activate();
  const StereoSpec& spec = rig_->stereo().spec();
  Observation obs;
  std::uint64_t last_sequence = 0;
  for (int t = 0; t < 4; ++t) {
    ASSERT_TRUE(rig_->step());
    const Status s = rig_->observe(obs);
    ASSERT_TRUE(s) << s;
    ASSERT_TRUE(obs.has_frame);
    for (const cv::Mat* m : {&obs.frame.left, &obs.frame.right}) {
      EXPECT_EQ(m->cols, spec.width);
      EXPECT_EQ(m->rows, spec.height);
      EXPECT_EQ(m->type(), CV_8UC3);
    }
    for (const auto& g : obs.joints) {
      EXPECT_EQ(g.state.stamp.time_ns, obs.frame.stamp.time_ns) << g.name;
      EXPECT_EQ(g.state.stamp.domain, obs.frame.stamp.domain) << g.name;
    }
    if (t > 0) {
      EXPECT_GT(obs.frame.stamp.sequence, last_sequence);
    }
    last_sequence = obs.frame.stamp.sequence;
    EXPECT_EQ(obs.tick, static_cast<std::uint64_t>(t + 1));
  }
}

TEST_P(StereoCameraContract, ImagesAreNotBlankAndEyesDiffer) {
  ASSERT_TRUE(rig_->has_stereo()) << "a camera case must declare a stereo camera";
  rig_->activate();
  Observation obs;
  ASSERT_TRUE(rig_->step());
  ASSERT_TRUE(rig_->observe(obs));
  double lo, hi;
  cv::minMaxLoc(obs.frame.left.reshape(1), &lo, &hi);
  EXPECT_GT(hi, 30.0) << "not a black image";
  EXPECT_GT(hi - lo, 10.0) << "not a flat image";
  EXPECT_GT(cv::norm(obs.frame.left, obs.frame.right, cv::NORM_L1), 0.0) << "two eyes see from two places";
}

TEST_P(StereoCameraContract, ReadingTwiceInOneTickGivesTheSameFrame) {
  ASSERT_TRUE(rig_->has_stereo()) << "a camera case must declare a stereo camera";
  rig_->activate();
  ASSERT_TRUE(rig_->step());
  StereoFrame a, b;
  ASSERT_TRUE(rig_->stereo().read(a));
  const cv::Mat left = a.left.clone();
  ASSERT_TRUE(rig_->stereo().read(b));
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(cv::norm(left, b.left, cv::NORM_INF), 0.0);
}

TEST_P(StereoCameraContract, PlacedTargetAppearsInTheSameTicksFrame) {
  ASSERT_TRUE(rig_->has_stereo()) << "a camera case must declare a stereo camera";
  rig_->activate();
  TargetPlacer* target = rig_->target_placer();
  GroundTruth* truth = rig_->ground_truth();
  if (!target || !truth) {
    // Not a skip: only a replay may lack them (it plays what was recorded, target included).
    EXPECT_FALSE(GetParam().follows_commands) << GetParam().name << " has no target placer or ground truth";
    return;
  }
  ASSERT_TRUE(rig_->step());
  StereoFrame before;
  ASSERT_TRUE(rig_->stereo().read(before));
  const cv::Mat left = before.left.clone();
  // Put the target 0.5 m in front of the left eye, on its optical axis.
  Eigen::Isometry3d eye;
  ASSERT_TRUE(truth->link_pose(truth->left_camera_frame(), eye));
  ASSERT_TRUE(target->place(eye * Eigen::Vector3d(0, 0, 0.5)));
  EXPECT_TRUE(target->position().has_value());
  StereoFrame after;
  ASSERT_TRUE(rig_->stereo().read(after));
  EXPECT_EQ(after.stamp, before.stamp) << "the same instant";
  const StereoSpec& spec = rig_->stereo().spec();
  const cv::Vec3b centre = after.left.at<cv::Vec3b>(static_cast<int>(spec.cy), static_cast<int>(spec.cx));
  EXPECT_GT(centre[0], 150) << "blue at the image centre";
  EXPECT_LT(centre[2], 120);
  EXPECT_GT(cv::norm(left, after.left, cv::NORM_L1), 0.0);
  ASSERT_TRUE(target->hide());
  EXPECT_FALSE(target->position().has_value());
  EXPECT_EQ(target->place(Eigen::Vector3d(std::nan(""), 0, 0)).code(), StatusCode::kInvalidArgument);
}

// The camera contract runs on the rigs that declare a camera: the serial device rigs
// are joint groups only (their cameras are other backends).
std::vector<BackendCase> camera_backend_cases() {
  std::vector<BackendCase> out;
  for (auto& c : all_backend_cases()) {
    if (c.name.rfind("ptu", 0) != 0 && c.name.rfind("dynamixel", 0) != 0) out.push_back(std::move(c));
  }
  return out;
}
INSTANTIATE_TEST_SUITE_P(Backends, StereoCameraContract, ::testing::ValuesIn(camera_backend_cases()), case_name);

// ----------------------------------------------------------------- Lifecycle
using LifecycleContract = BackendTest;

TEST_P(LifecycleContract, FullCycleTwiceGivesTheSameObservations) {
  std::uint64_t first = 0;
  for (int round = 0; round < 2; ++round) {
    if (round > 0) rig_->configure();
    EXPECT_EQ(rig_->lifecycle_state(), LifecycleState::kInactive);
    rig_->activate();
    EXPECT_EQ(rig_->lifecycle_state(), LifecycleState::kActive);
    const std::uint64_t h = run_and_hash(*rig_, 6);
    if (round == 0) {
      first = h;
    } else if (GetParam().deterministic) {
      EXPECT_EQ(h, first) << "configure again must start from the same state";
    }
    rig_->deactivate();
    EXPECT_EQ(rig_->lifecycle_state(), LifecycleState::kInactive);
    rig_->cleanup();
    EXPECT_EQ(rig_->lifecycle_state(), LifecycleState::kUnconfigured);
    EXPECT_THROW(rig_->joint_group(GetParam().groups.front().first), std::out_of_range);
  }
}

TEST_P(LifecycleContract, InactiveRigRefusesStepsAndCommands) {
  EXPECT_EQ(rig_->step().code(), StatusCode::kNotActive);
  rig_->activate();
  rig_->deactivate();
  EXPECT_EQ(rig_->step().code(), StatusCode::kNotActive);
  JointGroup& arm = first();
  EXPECT_EQ(arm.write(JointCommand::position(arm.last_command())).code(), StatusCode::kNotActive);
  JointGroupState s;
  EXPECT_TRUE(arm.read(s)) << "an inactive group still reports its state";
}

TEST_P(LifecycleContract, AComponentCanBeCleanedUpAndConfiguredAgain) {
  JointGroup& head = mover();
  head.cleanup();
  EXPECT_EQ(head.lifecycle_state(), LifecycleState::kUnconfigured);
  JointGroupState s;
  EXPECT_EQ(head.read(s).code(), StatusCode::kNotActive);
  head.configure();
  head.activate();
  EXPECT_TRUE(head.read(s));
  EXPECT_TRUE(head.write(JointCommand::position(s.position)));
  EXPECT_THROW(head.configure(), std::logic_error) << "configure from active is a caller bug";
}

INSTANTIATE_TEST_SUITE_P(Backends, LifecycleContract, ::testing::ValuesIn(all_backend_cases()), case_name);

}  // namespace
}  // namespace eyehand::rig::testing
