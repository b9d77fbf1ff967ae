// The world around the robot in the physics: a floor that holds (a falling box, an arm
// driven into it), the scene's bodies, the robot's lowest point, a free base, and a robot
// that starts inside the floor or a body named in a warning. Every expected value is a
// closed form of the geometry (a box's half height, a sole's depth in its URDF).
#include "model/kinematics.h"
#include "model/robot_model.h"
#include "model/rpy.h"
#include "sim/physics_world.h"
#include "sim/position_servo.h"
#include "tests/assets.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace eyehand::sim {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;

const std::string kHumanoidUrdf = std::string(EYEHAND_TEST_FIXTURES) + "/rig/humanoid.urdf";
constexpr double kSoleDepth = 0.925;  // m below the pelvis with every joint at 0 (the fixture's comment)

std::shared_ptr<const model::RobotModel> humanoid(double pelvis_z) {
  model::RobotModel m = model::load_urdf(kHumanoidUrdf);
  m.world_T_root.translation().z() = pelvis_z;
  return std::make_shared<const model::RobotModel>(std::move(m));
}

SceneBody box_body(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& at, double mass) {
  SceneBody b;
  b.name = name;
  model::Collision c;
  c.geometry.kind = model::Geometry::Kind::kBox;
  c.geometry.box_size = size;
  b.shapes.push_back(c);
  b.world_T_body.translation() = at;
  b.mass = mass;
  return b;
}

void run_seconds(PhysicsWorld& world, PositionServo& servo, double seconds) {
  const int ticks = static_cast<int>(std::lround(seconds / world.options().tick()));
  for (int t = 0; t < ticks; ++t) step_tick(world, servo);
}

TEST(World, AFreeBoxFallsAndRestsOnTheFloorAtItsHalfHeight) {
  PhysicsWorld world(humanoid(kSoleDepth));  // a robot standing clear of the box
  PositionServo servo(world);
  const Eigen::Vector3d size(0.2, 0.3, 0.1);
  const int box = world.add_body(box_body("box", size, {1.0, 0.5, 0.6}, 1.0));
  run_seconds(world, servo, 2.0);
  const Eigen::Isometry3d pose = world.body_pose(box);
  EXPECT_NEAR(pose.translation().z(), size.z() / 2, 1e-3);  // on the floor, within 1 mm
  EXPECT_NEAR(pose.translation().x(), 1.0, 1e-2);             // fell straight down (a few mm as it lands)
  EXPECT_NEAR(pose.linear()(2, 2), 1.0, 1e-6);                // and lies flat
}

TEST(World, WithoutTheFloorTheBoxFallsThrough) {
  PhysicsOptions options;
  options.floor = false;
  PhysicsWorld world(humanoid(kSoleDepth), options);
  PositionServo servo(world);
  const int box = world.add_body(box_body("box", {0.2, 0.3, 0.1}, {1.0, 0.5, 0.6}, 1.0));
  run_seconds(world, servo, 1.0);
  EXPECT_LT(world.body_pose(box).translation().z(), -1.0);  // 0.6 - g/2 t^2 = -4.3 m
}

TEST(World, AStaticBoxHoldsAFreeOneAndStaysPut) {
  PhysicsWorld world(humanoid(kSoleDepth));
  PositionServo servo(world);
  const int table = world.add_body(box_body("table", {0.8, 0.8, 0.7}, {1.5, 0.0, 0.35}, 0.0));
  const int cube = world.add_body(box_body("cube", {0.1, 0.1, 0.1}, {1.5, 0.1, 0.9}, 0.3));
  run_seconds(world, servo, 1.5);
  EXPECT_NEAR(world.body_pose(cube).translation().z(), 0.7 + 0.05, 1e-3);
  EXPECT_TRUE(world.body_pose(table).isApprox(Eigen::Isometry3d(Eigen::Translation3d(1.5, 0.0, 0.35)), 0.0));
  EXPECT_EQ(world.body_name(table), "table");
}

TEST(World, TheLowestPointIsTheSolesAndAWarningNamesTheLinksInTheFloor) {
  PhysicsWorld standing(humanoid(kSoleDepth));
  EXPECT_NEAR(standing.lowest_point(), 0.0, 1e-9);
  standing.check_initial_pose();
  for (const std::string& w : standing.warnings()) EXPECT_THAT(w, ::testing::Not(HasSubstr("floor"))) << w;

  PhysicsWorld sunk(humanoid(0.0));  // a bare URDF: the pelvis at the world's origin
  EXPECT_NEAR(sunk.lowest_point(), -kSoleDepth, 1e-9);
  sunk.check_initial_pose();
  // One warning for the floor, its links deepest first; the fixed base is among them.
  EXPECT_THAT(sunk.warnings(), Contains(AllOf(HasSubstr("links start inside the floor: 'left_foot' by 925.0 mm, 'right_foot' by 925.0 mm"),
                                              HasSubstr("'right_shin' by"), HasSubstr("'pelvis' by 75.0 mm"),
                                              HasSubstr("base: auto"))));
}

TEST(World, ALinkStartingInsideASceneBodyIsNamedWithIt) {
  PhysicsWorld world(humanoid(kSoleDepth));
  // A crate around the left knee (at y = 0.08, z = 0.45), clear of the right leg (y < -0.03).
  world.add_body(box_body("crate", {0.2, 0.2, 0.2}, {0.0, 0.15, 0.4}, 0.0));
  world.check_initial_pose();
  EXPECT_THAT(world.warnings(), Contains(AllOf(HasSubstr("inside object 'crate'"), HasSubstr("'left_shin' by"))));
  EXPECT_THAT(world.warnings(), ::testing::Not(Contains(HasSubstr("right_shin"))));
}

TEST(World, AnArmDrivenIntoTheFloorStopsOnIt) {
  // The KR5 stood up on the floor as its example rig does; the shoulder and elbow
  // commanded to where, by the robot's own geometry in Bullet, its hand is 0.2 m and
  // more under the floor.
  model::RobotModel kr5 = model::load_urdf(test::kKr5Urdf);
  kr5.world_T_root.translation() = Eigen::Vector3d(0, 0, 0.5);
  kr5.world_T_root.linear() = model::rpy_rotation({M_PI / 2, 0, 0});
  const auto robot = std::make_shared<const model::RobotModel>(std::move(kr5));
  Eigen::VectorXd down = Eigen::VectorXd::Zero(6);
  down[1] = 2.2;   // shoulder_pitch: the arm leans far forward and down
  down[2] = -0.5;  // elbow_pitch
  auto lowest_after = [&](bool floor, double& commanded_lowest) {
    PhysicsOptions options;
    options.floor = floor;
    PhysicsWorld world(robot, options);
    world.set_joint_positions(down);
    commanded_lowest = world.lowest_point();
    world.set_joint_positions(Eigen::VectorXd::Zero(6));
    PositionServo servo(world);
    servo.set_targets(down);
    run_seconds(world, servo, 3.0);
    return world.lowest_point();
  };
  double commanded = 0;
  const double with_floor = lowest_after(true, commanded);
  ASSERT_LT(commanded, -0.2) << "the command must reach into the floor";
  EXPECT_GT(with_floor, -0.01);  // on the floor: at most 1 cm into it
  EXPECT_LT(with_floor, 0.01);   // and touching it, held there by the servo
  const double without = lowest_after(false, commanded);
  EXPECT_LT(without, -0.15);  // the same command without the floor goes through
}

TEST(World, AFreeBaseFallsOntoTheFloorAndStands) {
  PhysicsOptions options;
  options.fixed_base = false;
  PhysicsWorld world(humanoid(kSoleDepth + 0.2), options);  // dropped from 0.2 m
  PositionServo servo(world);
  run_seconds(world, servo, 0.5);  // less than it takes to topple
  const Eigen::Isometry3d pelvis = world.link_pose(0);
  EXPECT_NEAR(pelvis.translation().z(), kSoleDepth, 5e-3);
  EXPECT_NEAR(world.lowest_point(), 0.0, 5e-3);
}

TEST(World, ABodyPlacedElsewhereIsThereAtRest) {
  PhysicsWorld world(humanoid(kSoleDepth));
  const int ball = world.add_body(box_body("ball", {0.05, 0.05, 0.05}, {2, 0, 1}, 0.0));
  world.set_body_pose(ball, Eigen::Isometry3d(Eigen::Translation3d(2.0, 1.0, 1.5)));
  EXPECT_TRUE(world.body_pose(ball).translation().isApprox(Eigen::Vector3d(2.0, 1.0, 1.5)));
  EXPECT_THROW(world.set_body_pose(ball, Eigen::Isometry3d(Eigen::Translation3d(NAN, 0, 0))), std::invalid_argument);
  EXPECT_THROW(world.add_body(box_body("flat", {0.1, 0.0, 0.1}, {0, 0, 1}, 1.0)), std::invalid_argument);
  EXPECT_THROW(world.body_pose(7), std::out_of_range);
}

}  // namespace
}  // namespace eyehand::sim
