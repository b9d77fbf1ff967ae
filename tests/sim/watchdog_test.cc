// The physics watchdog: a simulation that leaves the physically possible stops with an
// error naming the joint, instead of writing garbage.
#include "model/robot_model.h"
#include "sim/physics_world.h"
#include "sim/position_servo.h"
#include "tests/sim/stepped_goal.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace eyehand::sim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::shared_ptr<const model::RobotModel> rig() {
  return std::make_shared<const model::RobotModel>(
      model::load_urdf(std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf"));
}

TEST(Watchdog, ATorqueThatSpinsAJointPastItsVelocityLimitStopsTheRunNamingTheJoint) {
  const auto robot = rig();
  PhysicsOptions options;
  options.joint_limit_constraints = false;  // nothing but the watchdog may stop the joint
  PhysicsWorld world(robot, options);
  const int wrist = robot->joint_index("arm_joint_7");
  const auto movable = robot->movable_joints();
  const int q = static_cast<int>(std::find(movable.begin(), movable.end(), wrist) - movable.begin());
  Eigen::VectorXd torque = Eigen::VectorXd::Zero(world.dof());
  torque[q] = world.effort_limits()[q];  // the strongest the URDF allows, on the lightest link
  world.set_joint_torques(torque);
  try {
    for (int k = 0; k < 2500; ++k) world.step();  // 10 s
    FAIL() << "the watchdog did not trip; arm_joint_7 at " << world.joint_state().velocity[q] << " rad/s";
  } catch (const PhysicsDiverged& e) {
    // The joint it names (the wrist, or a neighbour its reaction spins) really is past a
    // bound, by the URDF's own limits and the measured state.
    EXPECT_THAT(e.what(), AllOf(HasSubstr("'" + e.joint() + "'"), HasSubstr("eyehand_rig.urdf")));
    const int named = static_cast<int>(std::find(movable.begin(), movable.end(), robot->joint_index(e.joint())) -
                                       movable.begin());
    const double v = std::abs(world.joint_state().velocity[named]), p = world.joint_state().position[named];
    const auto& joint = robot->joint(e.joint());
    EXPECT_TRUE(v > options.watchdog_velocity_cap || p < joint.lower - options.watchdog_limit_margin ||
                p > joint.upper + options.watchdog_limit_margin)
        << e.what();
  }
}

TEST(Watchdog, TheExperimentsMotionsNeverTripEvenAgainstTheUrdfVelocity) {
  const auto robot = rig();
  PhysicsOptions options;
  options.watchdog_velocity_factor = 3;  // the strict check, off by default
  PhysicsWorld world(robot, options);
  // The experiments' home posture (assets/README.md) and their two joints driven from
  // corner to corner of the reaching range at the URDF velocity (the rig's step limit),
  // harder than any protocol moves them.
  const auto movable = robot->movable_joints();
  auto q_of = [&](const std::string& joint) {
    return static_cast<int>(std::find(movable.begin(), movable.end(), robot->joint_index(joint)) - movable.begin());
  };
  Eigen::VectorXd home = Eigen::VectorXd::Zero(world.dof());
  home[q_of("arm_joint_3")] = M_PI / 2;
  home[q_of("arm_joint_5")] = M_PI / 2;
  home[q_of("arm_joint_6")] = -M_PI / 6;
  world.set_joint_positions(home);
  PositionServo servo(world);
  servo.hold(home);
  const double corners[4][2] = {{-40, 45}, {30, 95}, {-40, 95}, {30, 45}};  // deg
  for (const auto& c : corners) {
    Eigen::VectorXd target = home;
    target[q_of("arm_joint_2")] = c[0] * M_PI / 180;
    target[q_of("arm_joint_4")] = c[1] * M_PI / 180;
    testing::SteppedGoal goal(world, servo);  // as the rig sends them
    goal.set(target);
    EXPECT_NO_THROW(for (int t = 0; t < 50; ++t) goal.tick(world, servo)) << c[0] << ", " << c[1] << " deg";
  }
}

TEST(Watchdog, BadWatchdogOptionsAreNamed) {
  PhysicsOptions options;
  options.watchdog_velocity_factor = 0.5;  // below the limit itself
  EXPECT_THAT([&] { options.validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("watchdog_velocity_factor")));
}

}  // namespace
}  // namespace eyehand::sim
