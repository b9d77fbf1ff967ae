// Physics in the loop: real Bullet, headless, on the test arm and (when present) the rig.
#include "model/kinematics.h"
#include "sim/physics_world.h"
#include "sim/position_servo.h"
#include "tests/sim/stepped_goal.h"
#include "model/core/units.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

namespace eyehand::sim {
namespace {
using model::IkOptions;
using testing::SteppedGoal;
using model::IkResult;


std::vector<std::string> test_models() {
  std::vector<std::string> files = {std::string(EYEHAND_TEST_FIXTURES) + "/model/eyehand_test_arm/urdf/test_arm.urdf"};
  const std::string rig = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";
  if (std::filesystem::exists(rig)) files.push_back(rig);
  return files;
}

class PhysicsOnModel : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    robot_ = std::make_shared<const model::RobotModel>(model::load_urdf(GetParam()));
    kin_ = std::make_unique<model::Kinematics>(robot_);
    led_ = robot_->link_index("hand_led");
    chain_ = kin_->chain(led_);
  }

  // A random posture of the arm chain (other joints at 0) with every arm link well
  // above the table, so that nothing touches.
  // Every link below the second arm joint (the shoulder) stays above z = 1 m.
  bool is_free(const Eigen::VectorXd& q) const {
    const auto poses = kin_->link_poses(q);
    const int shoulder = robot_->joints[robot_->movable_joints()[chain_[1]]].child_link;
    bool clear = true;
    for (int l = led_; l != shoulder; l = robot_->joints[robot_->links[l].parent_joint].parent_link) {
      clear = clear && poses[l].translation().z() > 1.0;
    }
    return clear;
  }

  Eigen::VectorXd free_pose(std::mt19937_64& rng) const {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      Eigen::VectorXd q = kin_->clamp(Eigen::VectorXd::Zero(kin_->dof()));
      for (int i : chain_) q[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
      q = kin_->clamp(q);
      if (is_free(q)) return q;
    }
    ADD_FAILURE() << "no free pose found";
    return Eigen::VectorXd::Zero(kin_->dof());
  }

  std::shared_ptr<const model::RobotModel> robot_;
  std::unique_ptr<model::Kinematics> kin_;
  int led_ = -1;
  std::vector<int> chain_;
};

TEST(PhysicsOptions, DefaultsAreValidAndMakeA40msTick) {
  const PhysicsOptions options;
  EXPECT_NO_THROW(options.validate());
  EXPECT_DOUBLE_EQ(options.tick(), 0.04);
  PhysicsOptions bad;
  bad.time_step = -1;
  EXPECT_THAT([&] { bad.validate(); }, ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("time_step = -1")));
}

TEST(PositionServoOptions, DefaultsAreValidAndTheBandwidthIsBoundedByTheStep) {
  const PositionServoOptions options;
  EXPECT_NO_THROW(options.validate(PhysicsOptions{}.time_step));
  PositionServoOptions bad;
  bad.control_frequency_hz = 100;
  EXPECT_THAT([&] { bad.validate(0.004); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("control_frequency_hz")));
}

TEST_P(PhysicsOnModel, BulletLinkPosesMatchForwardKinematics) {
  PhysicsWorld world(robot_);
  PositionServo servo(world);
  std::mt19937_64 rng(3);
  double worst = 0;
  // Bullet's single-precision build rounds poses to float (1e-7 relative, sub-micrometre
  // on a metre-sized rig, more through the chain); its double build agrees to rounding.
  const double tolerance = PhysicsWorld::double_precision() ? 1e-6 : 1e-3;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q(kin_->dof());
    for (int i = 0; i < kin_->dof(); ++i) {
      const double lo = std::isfinite(kin_->lower_limits()[i]) ? kin_->lower_limits()[i] : -M_PI;
      const double hi = std::isfinite(kin_->upper_limits()[i]) ? kin_->upper_limits()[i] : M_PI;
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    world.set_joint_positions(q);
    servo.hold(q);
    const auto bullet = world.link_poses();
    const auto fk = kin_->link_poses(q);
    worst = std::max(worst, (bullet[led_].translation() - fk[led_].translation()).norm());
    for (std::size_t l = 0; l < fk.size(); ++l) {
      EXPECT_LT((bullet[l].translation() - fk[l].translation()).norm(), tolerance) << robot_->links[l].name;
      EXPECT_LT(Eigen::AngleAxisd(bullet[l].linear().transpose() * fk[l].linear()).angle(), tolerance) << robot_->links[l].name;
    }
  }
  EXPECT_LT(worst, tolerance);
}

TEST_P(PhysicsOnModel, HoldsAPoseAgainstGravityFor10Seconds) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    PhysicsWorld world(robot_);
    PositionServo servo(world);
    const Eigen::VectorXd q0 = free_pose(rng);
    world.set_joint_positions(q0);
    servo.hold(q0);
    // The pose is loaded: gravity needs torque at the shoulder.
    ASSERT_GT(world.gravity_torques().cwiseAbs().maxCoeff(), 1.0);
    double worst = 0;
    while (world.time() < 10.0 - 1e-9) {
      step_tick(world, servo);
      const JointState s = world.joint_state();
      for (int i : chain_) worst = std::max(worst, std::abs(s.position[i] - q0[i]));
    }
    EXPECT_LT(worst, 0.5 * kRadPerDeg) << "trial " << trial;
    EXPECT_NEAR(world.time(), 10.0, 1e-9);
  }
}

TEST_P(PhysicsOnModel, TracksAStepCommandWithin1DegreeIn1Second) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 3; ++trial) {
    PhysicsWorld world(robot_);
    PositionServo servo(world);
    Eigen::VectorXd q0, target;
    do {  // both postures clear of the table
      q0 = free_pose(rng);
      target = q0;
      target[chain_[0]] += 0.3;
      target[chain_[1]] -= 0.3;
      target[chain_[3]] += 0.3;
      target = kin_->clamp(target);
    } while (!is_free(target));
    world.set_joint_positions(q0);
    servo.hold(q0);
    servo.set_targets(target);
    for (int tick = 0; tick < 25; ++tick) step_tick(world, servo);  // 1 s
    const JointState s = world.joint_state();
    for (int i : chain_) EXPECT_LT(std::abs(s.position[i] - target[i]), 1.0 * kRadPerDeg) << "joint " << i << " trial " << trial;
    // ... and stays there.
    for (int tick = 0; tick < 25; ++tick) step_tick(world, servo);
    const JointState later = world.joint_state();
    for (int i : chain_) EXPECT_LT(std::abs(later.position[i] - target[i]), 1.0 * kRadPerDeg);
  }
}

// A target step 0.6 rad away: without the velocity limit the servo hands it to the PD
// whole, and the light joints, critically damped at 10 Hz, peak at w e^-1 x step, far
// above their URDF velocity; with it (the default) no joint moving alone goes faster
// than its URDF velocity, yet every one arrives. Moving all at once, the reaction
// torques of the others (the servo is decentralised: one PD per joint) push a joint
// up to about 10 % past it.
TEST_P(PhysicsOnModel, AServoedJointKeepsItsUrdfVelocityLimit) {
  std::mt19937_64 rng(23);
  const Eigen::VectorXd q0 = free_pose(rng);
  // The largest |velocity| / URDF velocity over the chain in 2 s after a step of the
  // `moved` joints; their positions at the end in *end.
  auto fastest = [&](bool limit_velocity, const std::vector<int>& moved, Eigen::VectorXd* end) {
    PhysicsWorld world(robot_);
    PositionServoOptions options;
    options.limit_velocity = limit_velocity;
    PositionServo servo(world, options);
    world.set_joint_positions(q0);
    servo.hold(q0);
    Eigen::VectorXd target = q0;
    for (int i : moved) target[i] += q0[i] > 0 ? -0.6 : 0.6;
    servo.set_targets(target);
    double most = 0;
    while (world.time() < 2.0 - 1e-9) {
      step(world, servo);
      for (int i : chain_) {
        most = std::max(most, std::abs(world.joint_state().velocity[i]) / world.velocity_limits()[i]);
      }
    }
    const Eigen::VectorXd q = world.joint_state().position;
    for (int i : moved) EXPECT_NEAR(q[i], target[i], 1.0 * kRadPerDeg) << "joint " << i;
    return most;
  };
  Eigen::VectorXd end;
  double alone_unlimited = 0, alone = 0;
  for (int i : chain_) {
    alone_unlimited = std::max(alone_unlimited, fastest(false, {i}, &end));
    alone = std::max(alone, fastest(true, {i}, &end));
  }
  EXPECT_GT(alone_unlimited, 1.5) << "a step of 0.6 rad does not exceed the URDF velocity: the checks prove nothing";
  EXPECT_LT(alone, 1.02) << "a joint moving alone reached " << alone << " times its URDF velocity";
  EXPECT_GT(fastest(false, chain_, &end), 1.5);
  const double together = fastest(true, chain_, &end);
  EXPECT_LT(together, 1.10) << "moving together, a joint reached " << together << " times its URDF velocity";
}

// The servo is made to demand more than the URDF allows (a target step, which it hands
// to the PD whole), so the clamp must act; then the plant's own response is the check: from
// rest, M qdd = tau - g holds for the clamped torque and not for the demanded one.
TEST_P(PhysicsOnModel, EffortStaysWithinTheUrdfLimits) {
  // A 0.1 ms step keeps the first step's velocity change small on light links, so the
  // step stays in the linear regime (no joint-limit or speed constraint acts) that
  // M qdd = tau - g describes.
  PhysicsOptions fine;
  fine.time_step = 1e-4;
  fine.substeps_per_tick = 400;
  PhysicsWorld world(robot_, fine);
  PositionServoOptions whole_steps;  // the target step reaches the PD at once
  whole_steps.limit_velocity = false;
  PositionServo servo(world, whole_steps);
  std::mt19937_64 rng(13);
  const Eigen::VectorXd start = free_pose(rng);
  world.set_joint_positions(start);
  servo.hold(start);
  servo.set_targets(kin_->upper_limits().cwiseMin(3.0));

  const Eigen::VectorXd limit = world.effort_limits();
  const Eigen::VectorXd demanded = servo.torques(world);
  int saturated = 0;
  for (int i = 0; i < world.dof(); ++i) saturated += limit[i] > 0 && std::abs(demanded[i]) > 1.5 * limit[i];
  ASSERT_GT(saturated, 0) << "the servo never demanded more than a limit: the clamp is not exercised";

  const Eigen::MatrixXd mass = world.mass_matrix();
  const Eigen::VectorXd gravity = world.gravity_torques();
  const Eigen::VectorXd v0 = world.joint_state().velocity;
  ASSERT_LT(v0.norm(), 1e-9) << "starts from rest, so no Coriolis or damping terms";
  world.set_joint_torques(demanded);
  world.step();
  const Eigen::VectorXd acceleration = (world.joint_state().velocity - v0) / world.options().time_step;
  const Eigen::VectorXd applied = mass * acceleration + gravity;  // what the plant actually felt

  for (int i = 0; i < world.dof(); ++i) {
    if (!(limit[i] > 0)) continue;
    // A joint resting on a limit stop is held by the stop, not by its motor alone.
    if (std::abs(start[i] - world.lower_limits()[i]) < 1e-6 || std::abs(start[i] - world.upper_limits()[i]) < 1e-6) continue;
    const double clamped = std::clamp(demanded[i], -limit[i], limit[i]);
    const std::string joint = robot_->joints[robot_->movable_joints()[i]].name;
    EXPECT_NEAR(applied[i], clamped, 0.05 * limit[i] + 1e-3) << joint << ": demanded " << demanded[i];
    if (std::abs(demanded[i]) > 1.5 * limit[i]) {
      EXPECT_GT(std::abs(applied[i] - demanded[i]), 0.4 * limit[i]) << joint << ": the demanded torque was not clamped";
    }
  }
  for (int tick = 0; tick < 10; ++tick) {
    step_tick(world, servo);
    for (int i = 0; i < world.dof(); ++i) {
      if (limit[i] > 0) {
        EXPECT_LE(std::abs(world.joint_state().effort[i]), limit[i] + 1e-9);
      }
    }
  }
}

TEST_P(PhysicsOnModel, RespectsJointLimits) {
  PhysicsWorld world(robot_);
  PositionServo servo(world);
  std::mt19937_64 rng(17);
  const Eigen::VectorXd q0 = free_pose(rng);
  world.set_joint_positions(q0);
  servo.hold(q0);
  // Command the wrist-side joints beyond their limits; arm joints beyond too (targets get clamped).
  Eigen::VectorXd beyond = q0;
  for (int k = 2; k < static_cast<int>(chain_.size()); ++k) {
    const int i = chain_[k];
    if (std::isfinite(kin_->upper_limits()[i])) beyond[i] = kin_->upper_limits()[i] + 1.0;
  }
  SteppedGoal goal(world, servo);
  goal.set(beyond);
  double overshoot = 0;
  for (int tick = 0; tick < 50; ++tick) {
    goal.tick(world, servo);
    EXPECT_TRUE((servo.targets().array() <= kin_->upper_limits().array()).all());
    const JointState s = world.joint_state();
    for (int i = 0; i < world.dof(); ++i) {
      overshoot = std::max({overshoot, s.position[i] - kin_->upper_limits()[i], kin_->lower_limits()[i] - s.position[i]});
    }
  }
  EXPECT_LT(overshoot, 0.5 * kRadPerDeg);
  // Teleporting beyond a limit clamps too.
  Eigen::VectorXd far = Eigen::VectorXd::Constant(world.dof(), 10.0);
  world.set_joint_positions(far);
  servo.hold(far);
  const JointState s = world.joint_state();
  for (int i = 0; i < world.dof(); ++i) EXPECT_LE(s.position[i], std::min(10.0, kin_->upper_limits()[i]) + 1e-6);
}

TEST_P(PhysicsOnModel, ArmDoesNotPassThroughTheTable) {
  PhysicsWorld world(robot_);
  PositionServo servo(world);
  std::mt19937_64 rng(19);
  const Eigen::VectorXd q0 = free_pose(rng);
  world.set_joint_positions(q0);
  servo.hold(q0);
  // A posture whose hand is 0.3 m below the table top, in front of the arm: the table
  // is in the way.
  const Eigen::Vector3d base = kin_->link_pose(q0, robot_->joints[robot_->movable_joints()[chain_[0]]].child_link).translation();
  const Eigen::Vector3d through(base.x() + 0.35, base.y(), 0.5);
  IkOptions options;
  options.max_iterations = 500;
  const IkResult ik = kin_->solve_position_ik(q0, led_, Eigen::Vector3d::Zero(), through, chain_, options);
  ASSERT_LT(ik.error, 0.05) << "test target not reachable kinematically";
  SteppedGoal goal(world, servo);
  goal.set(ik.q);
  double deepest = 0;
  bool touched = false;
  for (int tick = 0; tick < 75; ++tick) {
    goal.next(servo);
    for (int k = 0; k < world.options().substeps_per_tick; ++k) {
      step(world, servo);
      deepest = std::max(deepest, world.max_penetration());
      touched = touched || !world.contacts().empty();
    }
  }
  EXPECT_TRUE(touched);
  EXPECT_LT(deepest, 0.01);  // Bullet contacts are soft: a few mm at impact
  // The hand stays above the table top (0.7 m or more on both models).
  EXPECT_GT(world.link_pose(led_).translation().z(), 0.7);
}

// Self-collision stays meaningful with parent and grandparent pairs filtered out: the
// arm folded at the elbow and the wrist (rolled sideways, clear of the table) brings the
// fingers back onto the shoulder links, which stop them.
TEST(PhysicsOnRig, FoldedArmHitsItsOwnShoulder) {
  const std::string rig = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";
  const auto robot = std::make_shared<const model::RobotModel>(model::load_urdf(rig));
  const model::RobotModel& model = *robot;
  PhysicsWorld world(robot);
  PositionServo servo(world);
  const model::Kinematics kin(robot);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(world.dof());
  q[kin.q_index(model.joint_index("arm_joint_1"))] = M_PI / 2;
  world.set_joint_positions(q);
  servo.hold(q);
  q[kin.q_index(model.joint_index("arm_joint_4"))] = 2.0;
  q[kin.q_index(model.joint_index("arm_joint_6"))] = 2.0;
  servo.set_targets(q);
  const int finger = model.link_index("gripper_finger_left"), shoulder = model.link_index("arm_link_2");
  bool hit = false;
  double deepest = 0;
  for (int k = 0; k < 50 * world.options().substeps_per_tick; ++k) {
    step(world, servo);
    for (const ContactPair& c : world.contacts()) {
      hit = hit || (c.link_a == shoulder && c.link_b == finger) || (c.link_a == finger && c.link_b == shoulder);
      // No contact between a link and its parent or grandparent (filtered).
      EXPECT_FALSE(c.link_a == model.link_index("arm_link_3") && c.link_b == model.link_index("arm_link_5"));
      deepest = std::max(deepest, c.penetration);
    }
  }
  EXPECT_TRUE(hit);
  EXPECT_LT(deepest, 0.015);
}

// The hardest way into the table: from the straight pose (the whole arm's length and
// speed behind the hand) to a hand target 0.25 m below the table top. Nothing of the arm
// may sink into the table: contacts with it stay a few mm deep, and the LED and the arm's
// frames never get inside the top's volume (on the rig the straight arm's hand reaches
// the top's height beyond the table's edge and ends against the edge, beside the table).
TEST_P(PhysicsOnModel, ArmDrivenFromTheStraightPoseDoesNotPassThroughTheTable) {
  const int table = robot_->link_index("table");
  ASSERT_FALSE(robot_->links[table].collisions.empty());
  const model::Collision& slab = robot_->links[table].collisions.front();  // the top, first on both models
  const Eigen::Vector3d half = robot_->links[table].collisions.front().geometry.box_size / 2;
  const Eigen::VectorXd straight = kin_->clamp(Eigen::VectorXd::Zero(kin_->dof()));
  const Eigen::Vector3d centre = (kin_->link_pose(straight, table) * slab.origin).translation();
  const double top = centre.z() + half.z();
  // Inside the visual top slab (its lower face 4-5 cm below the surface) or below it
  // within the collision box, over the table's footprint.
  auto inside_table = [&](const Eigen::Vector3d& p) {
    return std::abs(p.x() - centre.x()) < half.x() && std::abs(p.y() - centre.y()) < half.y() && p.z() < top &&
           p.z() > top - 0.25;
  };
  PhysicsWorld world(robot_);
  PositionServo servo(world);
  world.set_joint_positions(straight);
  servo.hold(straight);
  const Eigen::Vector3d base = kin_->link_pose(straight, robot_->joints[robot_->movable_joints()[chain_[0]]].child_link).translation();
  const Eigen::Vector3d through(base.x() + 0.35, base.y(), top - 0.25);
  IkOptions options;
  options.max_iterations = 500;
  const IkResult ik = kin_->solve_position_ik(straight, led_, Eigen::Vector3d::Zero(), through, chain_, options);
  ASSERT_LT(ik.error, 0.05) << "test target not reachable kinematically";
  SteppedGoal goal(world, servo);
  goal.set(ik.q);
  const int first = robot_->joints[robot_->movable_joints()[chain_[0]]].child_link;
  double deepest = 0;
  bool touched = false;
  for (int k = 0; k < 75 * world.options().substeps_per_tick; ++k) {
    if (k % world.options().substeps_per_tick == 0) goal.next(servo);
    step(world, servo);
    for (const ContactPair& c : world.contacts()) {
      if (c.link_a != table && c.link_b != table) continue;
      touched = true;
      deepest = std::max(deepest, c.penetration);
    }
    const auto poses = world.link_poses();
    EXPECT_FALSE(inside_table(poses[led_].translation())) << "LED inside the table at t = " << world.time();
    for (int l = led_; l != first; l = robot_->joints[robot_->links[l].parent_joint].parent_link) {
      EXPECT_FALSE(inside_table(poses[l].translation())) << robot_->links[l].name << " inside the table";
    }
  }
  EXPECT_TRUE(touched);
  EXPECT_LT(deepest, 0.006);
}

TEST_P(PhysicsOnModel, SameCommandsGiveBitIdenticalTrajectories) {
  auto run = [&] {
    PhysicsWorld world(robot_);
    PositionServo servo(world);
    std::mt19937_64 rng(23);
    const Eigen::VectorXd start = free_pose(rng);
    world.set_joint_positions(start);
    servo.hold(start);
    std::vector<JointState> trajectory;
    SteppedGoal goal(world, servo);
    for (int tick = 0; tick < 100; ++tick) {
      if (tick % 10 == 0) goal.set(free_pose(rng));
      goal.tick(world, servo);
      trajectory.push_back(world.joint_state());
    }
    return trajectory;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].stamp, b[k].stamp);
    for (int i = 0; i < a[k].position.size(); ++i) {
      ASSERT_EQ(a[k].position[i], b[k].position[i]) << "tick " << k;
      ASSERT_EQ(a[k].velocity[i], b[k].velocity[i]) << "tick " << k;
      ASSERT_EQ(a[k].effort[i], b[k].effort[i]) << "tick " << k;
    }
  }
  // The run did move.
  EXPECT_GT((a.front().position - a.back().position).norm(), 0.1);
}

// Torque mode, the plant without its servo: from rest with zero motor torque the first
// step's joint accelerations are M^-1 (-g) by the plant's own Eigen mass matrix and
// gravity torques, against Bullet's Featherstone solver (single precision).
TEST_P(PhysicsOnModel, FreeFallFromRestFollowsTheMassMatrix) {
  PhysicsWorld world(robot_);
  std::mt19937_64 rng(11);
  world.set_joint_positions(free_pose(rng));
  const Eigen::VectorXd q0 = world.joint_state().position;
  const Eigen::MatrixXd mass = world.mass_matrix();
  ASSERT_TRUE(mass.isApprox(mass.transpose(), 1e-12));
  ASSERT_GT(mass.ldlt().vectorD().minCoeff(), 0.0) << "mass matrix not positive definite";
  const Eigen::VectorXd expected = mass.ldlt().solve(-world.gravity_torques());
  world.set_joint_torques(Eigen::VectorXd::Zero(world.dof()));
  world.step();
  const Eigen::VectorXd acceleration = world.joint_state().velocity / world.options().time_step;
  // Joints far inside their limits only: a limit constraint changes the acceleration.
  for (int i = 0; i < world.dof(); ++i) {
    if (q0[i] - world.lower_limits()[i] < 0.05 || world.upper_limits()[i] - q0[i] < 0.05) continue;
    EXPECT_NEAR(acceleration[i], expected[i], 0.02 * expected.cwiseAbs().maxCoeff() + 1e-3) << "joint " << i;
  }
  EXPECT_GT(expected.cwiseAbs().maxCoeff(), 1.0);  // gravity does move this arm
}

// Torque mode holding a pose: commanding exactly the gravity torques keeps the arm
// nearly still, while no torque lets it fall.
TEST_P(PhysicsOnModel, GravityTorquesHoldThePoseInTorqueMode) {
  // Every joint 0.3 rad (or m) into its range: no joint at a limit, where a limit
  // constraint would hold it whatever the torque.
  Eigen::VectorXd q0 = Eigen::VectorXd::Constant(kin_->dof(), 0.3);
  q0 = kin_->clamp(q0);
  auto drift_after = [&](bool compensate) {
    PhysicsWorld world(robot_);
    world.set_joint_positions(q0);
    for (int k = 0; k < 25; ++k) {  // 0.1 s
      world.set_joint_torques(compensate ? world.gravity_torques() : Eigen::VectorXd::Zero(world.dof()));
      world.step();
    }
    return (world.joint_state().position - q0).cwiseAbs().maxCoeff();
  };
  const double held = drift_after(true), fallen = drift_after(false);
  EXPECT_LT(held, 0.2 * fallen) << "held " << held << " rad, fallen " << fallen << " rad";
  EXPECT_GT(fallen, 0.005);
}

TEST_P(PhysicsOnModel, AModelBuiltFromATemporaryStaysAlive) {
  PhysicsWorld world(std::make_shared<const model::RobotModel>(model::load_urdf(GetParam())));
  PositionServo servo(world);
  step_tick(world, servo);
  EXPECT_EQ(world.model().links.size(), robot_->links.size());
  EXPECT_THROW(PhysicsWorld(nullptr), std::invalid_argument);
}

TEST_P(PhysicsOnModel, RejectsWrongSizes) {
  PhysicsWorld world(robot_);
  PositionServo servo(world);
  EXPECT_THROW(servo.set_targets(Eigen::VectorXd::Zero(world.dof() + 1)), std::invalid_argument);
  EXPECT_THROW(world.set_joint_positions(Eigen::VectorXd::Constant(world.dof(), NAN)), std::invalid_argument);
  EXPECT_THROW(world.set_joint_torques(Eigen::VectorXd::Constant(world.dof(), NAN)), std::invalid_argument);
  EXPECT_THROW(world.set_joint_torques(Eigen::VectorXd::Zero(world.dof() - 1)), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Models, PhysicsOnModel, ::testing::ValuesIn(test_models()),
                         [](const auto& info) { return std::filesystem::path(info.param).stem().string(); });

}  // namespace
}  // namespace eyehand::sim
