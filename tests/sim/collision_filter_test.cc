// Which parts of a robot collide: the self_collision modes on eyehand's rig, and shapes
// that overlap at the initial pose (common in public URDFs) excluded and reported
// instead of pushing the joints apart from the first step.
#include "model/robot_model.h"
#include "sim/physics_world.h"
#include "sim/position_servo.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace eyehand::sim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::shared_ptr<const model::RobotModel> shipped_rig() {
  return std::make_shared<const model::RobotModel>(
      model::load_urdf(std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf"));
}

// A base and a chain of three links: j1, j2 about z, j3 about x. At rest link3's box
// hangs back down the chain into link1's (link1's box spans z 0.1..0.4 on the axis,
// link3's 0.25..0.35), as a coarse collision mesh does; with j3 at 0.5 rad it clears.
std::shared_ptr<const model::RobotModel> overlapping_chain() {
  auto link = [](const std::string& name, const std::string& box_xyz, const std::string& size) {
    return "<link name='" + name + "'><inertial><mass value='1'/><inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial>"
           "<collision><origin xyz='" + box_xyz + "'/><geometry><box size='" + size + "'/></geometry></collision></link>";
  };
  auto joint = [](const std::string& name, const std::string& parent, const std::string& child, const std::string& xyz,
                  const std::string& axis) {
    return "<joint name='" + name + "' type='revolute'><parent link='" + parent + "'/><child link='" + child +
           "'/><origin xyz='" + xyz + "'/><axis xyz='" + axis + "'/><limit lower='-1' upper='1' effort='100' velocity='2'/></joint>";
  };
  const std::string xml = "<robot name='overlap'>" + link("base", "0 0 0", "0.2 0.2 0.2") +
                          link("link1", "0 0 0.15", "0.05 0.05 0.3") + link("link2", "0 0 0.15", "0.05 0.05 0.3") +
                          link("link3", "0 0 -0.4", "0.05 0.05 0.1") + joint("j1", "base", "link1", "0 0 0.1", "0 0 1") +
                          joint("j2", "link1", "link2", "0 0 0.3", "0 0 1") + joint("j3", "link2", "link3", "0 0 0.3", "1 0 0") +
                          "</robot>";
  return std::make_shared<const model::RobotModel>(model::parse_urdf(xml, ".", "overlap.urdf"));
}

TEST(CollisionFilter, TheModesDecideWhichPairsOfTheShippedRigCollide) {
  const auto robot = shipped_rig();
  const int table = robot->link_index("table"), upper_arm = robot->link_index("arm_link_2");
  const int forearm = robot->link_index("arm_link_4"), hand = robot->link_index("arm_link_7");
  const int shoulder = robot->link_index("arm_link_1");
  auto collides = [&](SelfCollision mode, int a, int b) {
    PhysicsOptions options;
    options.self_collision = mode;
    return PhysicsWorld(robot, options).collides(a, b);
  };
  EXPECT_FALSE(collides(SelfCollision::kNone, table, hand));
  EXPECT_TRUE(collides(SelfCollision::kBase, table, hand));
  EXPECT_FALSE(collides(SelfCollision::kBase, upper_arm, hand));
  EXPECT_TRUE(collides(SelfCollision::kAdjacentExcluded, upper_arm, hand));
  EXPECT_FALSE(collides(SelfCollision::kAdjacentExcluded, shoulder, robot->link_index("arm_link_3")));  // grandparent
  EXPECT_TRUE(collides(SelfCollision::kAll, shoulder, robot->link_index("arm_link_3")));
  EXPECT_FALSE(collides(SelfCollision::kAll, robot->link_index("arm_link_3"), forearm));  // parent and child
}

TEST(CollisionFilter, ShapesOverlappingAtTheInitialPoseAreExcludedAndReported) {
  const auto robot = overlapping_chain();
  PhysicsOptions options;
  options.self_collision = SelfCollision::kAll;  // link1 and link3 would collide
  options.floor = false;  // its base half under the floor is another warning (world_test.cc)
  PhysicsWorld world(robot, options);
  PositionServo servo(world);
  servo.hold(world.joint_state().position);
  world.check_initial_pose();
  ASSERT_EQ(world.excluded_overlaps().size(), 1u);
  const ContactPair& pair = world.excluded_overlaps()[0];
  EXPECT_EQ(pair.link_a, robot->link_index("link1"));
  EXPECT_EQ(pair.link_b, robot->link_index("link3"));
  EXPECT_GT(pair.penetration, 0.01);
  ASSERT_EQ(world.warnings().size(), 1u);
  EXPECT_THAT(world.warnings()[0], AllOf(HasSubstr("'link1'"), HasSubstr("'link3'"), HasSubstr("excluded")));
  // Held for 2 s, nothing pushes the joints: they stay where they were.
  for (int t = 0; t < 50; ++t) step_tick(world, servo);
  EXPECT_LT(world.joint_state().position.cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_TRUE(world.contacts().empty());
}

TEST(CollisionFilter, WithoutTheExclusionTheSameOverlapPushesTheJoints) {
  // The control experiment: the overlapping pair, had it been left in, makes contact.
  const auto robot = overlapping_chain();
  PhysicsOptions options;
  options.self_collision = SelfCollision::kAll;
  PhysicsWorld world(robot, options);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(world.dof());
  q[2] = 0.5;  // swung clear at the initial pose: nothing to exclude...
  world.set_joint_positions(q);
  world.check_initial_pose();
  q[2] = 0.0;  // ...then back into link1
  world.set_joint_positions(q);
  world.step();
  bool found = false;
  for (const ContactPair& c : world.contacts()) {
    found = found || (c.link_a == robot->link_index("link1") && c.link_b == robot->link_index("link3"));
  }
  EXPECT_TRUE(world.excluded_overlaps().empty());
  EXPECT_TRUE(found) << "link3 inside link1 makes contact when not excluded";
}

TEST(CollisionFilter, AnEffortOfZeroIsReportedNamingTheJoints) {
  const std::string xml =
      "<robot name='r'><link name='a'/><link name='b'><inertial><mass value='1'/><inertia ixx='0.01' iyy='0.01' izz='0.01' "
      "ixy='0' ixz='0' iyz='0'/></inertial></link><joint name='spin' type='continuous'><parent link='a'/><child link='b'/>"
      "<axis xyz='0 0 1'/></joint></robot>";
  PhysicsWorld world(std::make_shared<const model::RobotModel>(model::parse_urdf(xml, ".", "r.urdf")));
  ASSERT_EQ(world.warnings().size(), 2u);
  EXPECT_THAT(world.warnings()[0], AllOf(HasSubstr("'spin'"), HasSubstr("effort 0"), HasSubstr("not limited")));
  EXPECT_THAT(world.warnings()[1], AllOf(HasSubstr("'spin'"), HasSubstr("velocity 0"), HasSubstr("any speed")));
}

// A 1 kg point-like mass 0.5 m out on a horizontal arm needs 1 x 9.81 x 0.5 = 4.905 N m
// at the hinge: an effort limit of 2 N m cannot hold it, one of 10 can.
std::vector<std::string> hinge_warnings(double effort) {
  const std::string xml =
      "<robot name='r'><link name='a'/><link name='b'><inertial><origin xyz='0.5 0 0'/><mass value='1'/>"
      "<inertia ixx='1e-4' iyy='1e-4' izz='1e-4' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<joint name='shoulder' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 1 0'/>"
      "<limit lower='-1' upper='1' effort='" + std::to_string(effort) + "' velocity='1'/></joint></robot>";
  PhysicsWorld world(std::make_shared<const model::RobotModel>(model::parse_urdf(xml, ".", "r.urdf")));
  world.check_initial_pose();
  return world.warnings();
}

TEST(CollisionFilter, AJointTooWeakToHoldItsInitialPoseIsReportedWithBothTorques) {
  const std::vector<std::string> weak = hinge_warnings(2.0);
  ASSERT_EQ(weak.size(), 1u);
  EXPECT_THAT(weak[0], AllOf(HasSubstr("'shoulder'"), HasSubstr("4.9"), HasSubstr("effort limit 2"),
                             HasSubstr("cannot hold")));
  EXPECT_TRUE(hinge_warnings(10.0).empty());
}

}  // namespace
}  // namespace eyehand::sim
