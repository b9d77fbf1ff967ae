#include "model/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace eyehand::model {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kFixtures = std::string(EYEHAND_TEST_FIXTURES) + "/model/";
const std::string kTestArm = kFixtures + "eyehand_test_arm/urdf/test_arm.urdf";

std::string load_error(const std::string& file) {
  try {
    load_urdf(kFixtures + file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " loaded without an error";
  return "";
}

TEST(UrdfLoader, LoadsTheTestArmAsATreeInDepthFirstOrder) {
  const RobotModel model = load_urdf(kTestArm);
  EXPECT_EQ(model.name, "eyehand_test_arm");
  EXPECT_EQ(model.links[model.root_link].name, "world");
  EXPECT_EQ(model.links.size(), 20u);
  EXPECT_EQ(model.joints.size(), 19u);
  // Parents come before children, and each joint's child link points back to it.
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[j];
    EXPECT_LT(joint.parent_link, joint.child_link);
    EXPECT_EQ(model.links[joint.child_link].parent_joint, j);
  }
  // Two branches from the world: the table with the arm, and the head post.
  EXPECT_EQ(model.links[model.root_link].child_joints.size(), 2u);
  EXPECT_EQ(model.movable_joints().size(), 11u);
}

TEST(UrdfLoader, ReadsJointsLimitsAndDynamics) {
  const RobotModel model = load_urdf(kTestArm);
  const Joint& shoulder = model.joint("arm_joint_2");
  EXPECT_EQ(shoulder.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(shoulder.lower, -2.0);
  EXPECT_DOUBLE_EQ(shoulder.upper, 2.0);
  EXPECT_DOUBLE_EQ(shoulder.effort, 150.0);
  EXPECT_DOUBLE_EQ(shoulder.damping, 0.5);
  EXPECT_TRUE(shoulder.axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(shoulder.origin.translation().z(), 0.15, 1e-12);

  const Joint& wrist = model.joint("arm_joint_7");
  EXPECT_EQ(wrist.type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(wrist.lower) && wrist.lower < 0);
  EXPECT_TRUE(std::isinf(wrist.upper) && wrist.upper > 0);

  // The mimic finger stays an ordinary prismatic joint.
  const Joint& finger = model.joint("finger_right_joint");
  EXPECT_EQ(finger.type, JointType::kPrismatic);
  EXPECT_TRUE(finger.axis.isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(finger.upper, 0.03);
}

TEST(UrdfLoader, ReadsInertialsMaterialsAndLoadsMeshes) {
  const RobotModel model = load_urdf(kTestArm);
  const Link& link2 = model.link("arm_link_2");
  ASSERT_TRUE(link2.inertial.has_value());
  EXPECT_DOUBLE_EQ(link2.inertial->mass, 2.5);
  EXPECT_NEAR(link2.inertial->origin.translation().z(), 0.075, 1e-12);
  EXPECT_FALSE(model.link("hand_led").inertial.has_value());

  ASSERT_EQ(link2.visuals.size(), 1u);
  const Geometry& g = link2.visuals[0].geometry;
  EXPECT_EQ(g.kind, Geometry::Kind::kMesh);  // package:// through the URDF's ancestors
  ASSERT_TRUE(g.mesh);
  EXPECT_EQ(g.mesh_file.filename(), "upper_arm.obj");
  EXPECT_TRUE(g.mesh->has_file_colors);

  const Geometry& forearm = model.link("arm_link_4").visuals[0].geometry;  // relative path
  ASSERT_TRUE(forearm.mesh);
  EXPECT_EQ(forearm.mesh_file.filename(), "forearm.stl");

  const auto& led = model.link("hand_led").visuals.at(0);
  ASSERT_TRUE(led.material.has_value());
  EXPECT_EQ(led.material->name, "led_red");
  EXPECT_TRUE(led.material->emissive);
  EXPECT_TRUE(led.material->rgba.isApprox(Eigen::Vector4d(1, 0, 0, 1)));
  EXPECT_FALSE(model.link("arm_link_1").visuals.at(0).material->emissive);
}

TEST(UrdfLoader, ResolvesPackagesThroughExplicitRootsFirst) {
  ModelLoadOptions options;
  options.package_roots = {kFixtures};
  const RobotModel model = load_urdf(kTestArm, options);
  EXPECT_EQ(model.link("arm_link_6").collisions.at(0).geometry.mesh_file.filename(), "wrist.stl");
}

TEST(UrdfLoader, ResolvesPackagesThroughTheEnvironment) {
  // A URDF given as a string has no folder to search above: only the environment helps.
  const std::string xml = R"(<robot name="r"><link name="a"><visual><geometry>
      <mesh filename="package://eyehand_test_arm/meshes/wrist.stl"/></geometry></visual></link></robot>)";
  EXPECT_THROW(parse_urdf(xml, "/", "inline"), std::runtime_error);
  setenv("EYEHAND_PACKAGE_PATH", ("/nonexistent:" + kFixtures).c_str(), 1);
  const RobotModel model = parse_urdf(xml, "/", "inline");
  unsetenv("EYEHAND_PACKAGE_PATH");
  EXPECT_EQ(model.links.at(0).visuals.at(0).geometry.mesh_file.filename(), "wrist.stl");
}

TEST(UrdfLoader, NameLookupsThrowNamingTheMissingName) {
  const RobotModel model = load_urdf(kTestArm);
  EXPECT_TRUE(model.has_link("hand_led"));
  EXPECT_FALSE(model.has_joint("nope"));
  try {
    model.link_index("nope");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(), HasSubstr("'nope'"));
  }
}

TEST(UrdfLoaderBadInput, MalformedXml) {
  const std::string m = load_error("bad_malformed_xml.urdf");
  EXPECT_THAT(m, HasSubstr("bad_malformed_xml.urdf"));
  EXPECT_THAT(m, HasSubstr("malformed XML at line"));
}

TEST(UrdfLoaderBadInput, UnknownJointType) {
  const std::string m = load_error("bad_unknown_joint_type.urdf");
  EXPECT_THAT(m, HasSubstr("bad_unknown_joint_type.urdf: joint 'shoulder': unknown joint type 'hinge'"));
}

TEST(UrdfLoaderBadInput, RevoluteWithoutLimit) {
  EXPECT_THAT(load_error("bad_revolute_without_limit.urdf"),
              HasSubstr("bad_revolute_without_limit.urdf: joint 'elbow': revolute joint has no <limit>"));
}

TEST(UrdfLoaderBadInput, PrismaticWithoutLimit) {
  EXPECT_THAT(load_error("bad_prismatic_without_limit.urdf"),
              HasSubstr("bad_prismatic_without_limit.urdf: joint 'finger_joint': prismatic joint has no <limit>"));
}

TEST(UrdfLoaderBadInput, MissingMesh) {
  const std::string m = load_error("bad_missing_mesh.urdf");
  EXPECT_THAT(m, HasSubstr("bad_missing_mesh.urdf: link 'upper_arm': visual 0: mesh 'meshes/does_not_exist.stl' not found"));
}

TEST(UrdfLoaderBadInput, UnparseableMesh) {
  const std::string m = load_error("bad_unparseable_mesh.urdf");
  EXPECT_THAT(m, HasSubstr("bad_unparseable_mesh.urdf: link 'upper_arm': visual 0: "));
  EXPECT_THAT(m, HasSubstr("broken_mesh.dae: cannot parse the mesh"));
}

TEST(UrdfLoaderBadInput, LinkChildOfTwoJoints) {
  EXPECT_THAT(load_error("bad_child_of_two_joints.urdf"),
              HasSubstr("bad_child_of_two_joints.urdf: link 'forearm': is the child of two joints, 'elbow' and 'shortcut'"));
}

TEST(UrdfLoaderBadInput, Cycle) {
  const std::string m = load_error("bad_cycle.urdf");
  EXPECT_THAT(m, HasSubstr("bad_cycle.urdf: joint '"));
  EXPECT_THAT(m, HasSubstr("closes a cycle"));
}

TEST(UrdfLoaderBadInput, JointNamingAnAbsentLink) {
  EXPECT_THAT(load_error("bad_absent_link.urdf"),
              HasSubstr("bad_absent_link.urdf: joint 'elbow': child link 'forearm' does not exist"));
}

TEST(UrdfLoaderBadInput, DuplicateLink) {
  EXPECT_THAT(load_error("bad_duplicate_link.urdf"),
              HasSubstr("bad_duplicate_link.urdf: link 'upper_arm': defined twice"));
}

TEST(UrdfLoaderBadInput, MissingFile) {
  EXPECT_THAT(load_error("no_such_file.urdf"), HasSubstr("no_such_file.urdf: cannot open the file"));
}

TEST(UrdfLoaderBadInput, MalformedNumbersNameTheElement) {
  const std::string mass = R"(<robot name="r"><link name="a"><inertial><mass value="abc"/></inertial></link></robot>)";
  EXPECT_THAT([&] { parse_urdf(mass, "/", "inline.urdf"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("inline.urdf: link 'a': <mass> value='abc' is not a number")));
  const std::string origin = R"(<robot name="r"><link name="a"/><link name="b"/>
      <joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="1 2"/></joint></robot>)";
  EXPECT_THAT([&] { parse_urdf(origin, "/", "inline.urdf"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("inline.urdf: joint 'j': <origin> xyz='1 2' is not 3 numbers")));
}

// A link whose inertia no rigid body can have is refused naming it, not "repaired".
TEST(UrdfLoaderBadInput, PhysicallyImpossibleInertiaNamesTheLink) {
  auto robot = [](const std::string& inertia) {
    return "<robot name='r'><link name='a'/><link name='arm'><inertial><mass value='1'/><inertia " + inertia +
           "/></inertial></link><joint name='j' type='revolute'><parent link='a'/><child link='arm'/>"
           "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  };
  EXPECT_THAT([&] { parse_urdf(robot("ixx='-0.01' iyy='0.02' izz='0.02' ixy='0' ixz='0' iyz='0'"), "/", "neg.urdf"); },
              ::testing::ThrowsMessage<std::runtime_error>(AllOf(
                  HasSubstr("neg.urdf: link 'arm': <inertia> is not positive semi-definite"), HasSubstr("-0.01"))));
  // Diagonal fine, products too large: a negative principal moment.
  EXPECT_THAT([&] { parse_urdf(robot("ixx='0.01' iyy='0.01' izz='0.01' ixy='0.02' ixz='0' iyz='0'"), "/", "prod.urdf"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("prod.urdf: link 'arm': <inertia> is not positive")));
  EXPECT_THAT([&] { parse_urdf(robot("ixx='0.01' iyy='0.01' izz='0.05' ixy='0' ixz='0' iyz='0'"), "/", "tri.urdf"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("tri.urdf: link 'arm': <inertia> breaks the triangle inequality")));
  EXPECT_THAT([&] { parse_urdf(robot("ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'").replace(
                                   robot("").find("value='1'"), 9, "value='-2'"),
                               "/", "mass.urdf"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("mass.urdf: link 'arm': <mass> value='-2' must be finite and non-negative")));
  // A thin rod (one moment 0, the others equal) and a point mass are real bodies.
  EXPECT_NO_THROW(parse_urdf(robot("ixx='0.01' iyy='0.01' izz='0' ixy='0' ixz='0' iyz='0'"), "/", "rod.urdf"));
  EXPECT_NO_THROW(parse_urdf(robot("ixx='0' iyy='0' izz='0' ixy='0' ixz='0' iyz='0'"), "/", "point.urdf"));
}

}  // namespace
}  // namespace eyehand::model
