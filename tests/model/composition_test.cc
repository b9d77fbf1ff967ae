// Several URDFs as one model (model/composition.h): dart-doc's KR5 with eyehand's pan-tilt
// head on the world and a marker on its palm. The composed model's kinematics are checked
// against each URDF loaded alone (a second, independent model of each part), and the head
// URDF against the rig URDF it was cut from.
#include "model/composition.h"
#include "model/kinematics.h"
#include "model/rpy.h"
#include "tests/assets.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <random>
#include <set>

namespace eyehand::model {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kHeadUrdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/pan_tilt_head.urdf";
const std::string kMarkerUrdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/hand_marker.urdf";

Eigen::Isometry3d pose(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rpy_rotation(rpy);
  t.translation() = xyz;
  return t;
}

// The KR5 stood up as assets/rigs/kr5_pan_tilt.yaml stands it, the head on the world
// beside it, the marker on the palm.
ModelAssembly kr5_with_head() {
  ModelAssembly a;
  a.urdf = test::kKr5Urdf;
  a.world_T_root = pose({0, 0, 0.5}, {M_PI / 2, 0, 0});
  a.attachments.push_back({"head", "", kHeadUrdf, "world", pose({0.45, -1.25, 0}, {0, 0, 1.65})});
  a.attachments.push_back({"hand", "", kMarkerUrdf, "palm", pose({0.042, 0, 0}, {0, 0, 0})});
  return a;
}

std::shared_ptr<const RobotModel> load_alone(const std::string& urdf, const Eigen::Isometry3d& world_T_root) {
  ModelLoadOptions light;
  light.load_meshes = false;
  RobotModel m = load_urdf(urdf, light);
  m.world_T_root = world_T_root;
  return std::make_shared<const RobotModel>(std::move(m));
}

std::vector<std::string> movable_names(const RobotModel& m) {
  std::vector<std::string> out;
  for (int j : m.movable_joints()) out.push_back(m.joints[j].name);
  return out;
}

TEST(Composition, TheComposedModelHasBothRobotsJointsTheArmsFirst) {
  const RobotModel robot = load_model(kr5_with_head(), false);
  EXPECT_EQ(movable_names(robot), (std::vector<std::string>{"shoulder_yaw", "shoulder_pitch", "elbow_pitch", "elbow_roll",
                                                            "wrist_pitch", "wrist_roll", "head_pan_joint", "head_tilt_joint"}));
  const RobotModel kr5 = load_urdf(test::kKr5Urdf, {{}, false});
  const RobotModel head = load_urdf(kHeadUrdf, {{}, false});
  EXPECT_EQ(robot.links.size(), kr5.links.size() + head.links.size() + 1);  // + the marker
  EXPECT_EQ(robot.joints.size(), kr5.joints.size() + head.joints.size() + 2);  // + the two carrying joints
  EXPECT_FALSE(robot.joint("head_attach_joint").movable());
  EXPECT_EQ(robot.links[robot.joint("head_attach_joint").parent_link].name, "world");  // the KR5's root
  EXPECT_EQ(robot.links[robot.joint("hand_attach_joint").parent_link].name, "palm");
  // Parents before children, each link's parent joint pointing at it: what kinematics and
  // the physics world build on.
  for (int j = 0; j < static_cast<int>(robot.joints.size()); ++j) {
    EXPECT_LT(robot.joints[j].parent_link, robot.joints[j].child_link) << robot.joints[j].name;
    EXPECT_EQ(robot.links[robot.joints[j].child_link].parent_joint, j) << robot.joints[j].name;
    const auto& children = robot.links[robot.joints[j].parent_link].child_joints;
    EXPECT_EQ(std::count(children.begin(), children.end(), j), 1) << robot.joints[j].name;
  }
}

// Every link of each part sits where that part's own URDF, loaded alone and placed where
// the rig says, puts it, at random joint values.
TEST(Composition, ForwardKinematicsPlaceEachPartWhereItsOwnUrdfDoes) {
  const ModelAssembly assembly = kr5_with_head();
  const Kinematics whole(std::make_shared<const RobotModel>(load_model(assembly, false)));
  const Kinematics kr5(load_alone(test::kKr5Urdf, assembly.world_T_root));
  const Kinematics head(load_alone(kHeadUrdf, assembly.attachments[0].parent_T_root));
  ASSERT_EQ(whole.dof(), kr5.dof() + head.dof());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(whole.dof());
    for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
    const auto poses = whole.link_poses(q);
    const auto arm = kr5.link_poses(q.head(kr5.dof()));
    const auto cameras = head.link_poses(q.tail(head.dof()));
    for (std::size_t l = 0; l < kr5.model().links.size(); ++l) {
      const int w = whole.model().link_index(kr5.model().links[l].name);
      EXPECT_TRUE(poses[w].isApprox(arm[l], 1e-12)) << kr5.model().links[l].name;
    }
    for (std::size_t l = 0; l < head.model().links.size(); ++l) {
      const int w = whole.model().link_index(head.model().links[l].name);
      EXPECT_TRUE(poses[w].isApprox(cameras[l], 1e-12)) << head.model().links[l].name;
    }
    const Eigen::Isometry3d palm = poses[whole.model().link_index("palm")];
    EXPECT_LT((poses[whole.model().link_index("hand_marker")].translation() - palm * Eigen::Vector3d(0.042, 0, 0)).norm(), 1e-12);
  }
  // And in closed form: at pan = tilt = 0 the cameras' centre is 1.37 + 0.06 + 0.12 m above
  // the post's foot (assets/README.md, "The head"), looking along the post's +x.
  const Eigen::Isometry3d centre = whole.link_pose(Eigen::VectorXd::Zero(whole.dof()), whole.model().link_index("camera_optical_frame"));
  EXPECT_LT((centre.translation() - Eigen::Vector3d(0.45, -1.25, 1.55)).norm(), 1e-9);
  EXPECT_LT((centre.linear().col(2) - Eigen::Vector3d(std::cos(1.65), std::sin(1.65), 0)).norm(), 1e-8);
}

TEST(Composition, FixedJointsMoveAnAttachedPartToo) {
  ModelAssembly assembly = kr5_with_head();
  const Eigen::Isometry3d moved = pose({1.0, 0.5, 0.0}, {0, 0, -2.0});
  assembly.fixed_joints.emplace_back(attachment_joint_name("head"), moved);
  const Kinematics whole(std::make_shared<const RobotModel>(load_model(assembly, false)));
  const Eigen::Isometry3d post = whole.link_pose(Eigen::VectorXd::Zero(whole.dof()), whole.model().link_index("head_post"));
  // The carrier hangs from the KR5's root, which the base pose places: the new origin is
  // taken in the root's frame, as every fixed joint's is.
  EXPECT_TRUE(post.isApprox(assembly.world_T_root * moved, 1e-12));
}

std::string error_of(const ModelAssembly& assembly) {
  try {
    load_model(assembly, false);
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "the assembly loaded";
  return "";
}

// eyehand's own rig already has a head: attaching the head URDF to it clashes on the
// post's link name, and the message names the name and both files.
TEST(Composition, ANameClashIsRefusedNamingTheNameAndBothFiles) {
  ModelAssembly a;
  a.urdf = test::kRigUrdf;
  a.attachments.push_back({"second_head", "rig.yaml:7: attach.second_head", kHeadUrdf, "world", Eigen::Isometry3d::Identity()});
  const std::string message = error_of(a);
  EXPECT_THAT(message, AllOf(HasSubstr("rig.yaml:7: attach.second_head"), HasSubstr("link 'head_post'"),
                             HasSubstr("pan_tilt_head.urdf"), HasSubstr("eyehand_rig.urdf")));
  // A clash with an earlier attachment names that attachment's file, not the model's.
  ModelAssembly twice = kr5_with_head();
  twice.attachments.push_back({"other_hand", "", kMarkerUrdf, "shoulder", Eigen::Isometry3d::Identity()});
  const std::string again = error_of(twice);
  EXPECT_THAT(again, AllOf(HasSubstr("link 'hand_marker' of " + std::filesystem::absolute(kMarkerUrdf).string() +
                                     " is also a link of " + std::filesystem::absolute(kMarkerUrdf).string())));
}

TEST(Composition, BadAttachmentsAreRefusedByName) {
  ModelAssembly no_parent = kr5_with_head();
  no_parent.attachments[1].parent = "flange";
  no_parent.attachments[1].label = "rig.yaml:12: attach.hand";
  EXPECT_THAT(error_of(no_parent), AllOf(HasSubstr("rig.yaml:12: attach.hand"), HasSubstr("parent 'flange'"), HasSubstr("palm")));
  ModelAssembly missing = kr5_with_head();
  missing.attachments[0].urdf = "/nonexistent/head.urdf";
  EXPECT_THAT(error_of(missing), AllOf(HasSubstr("head"), HasSubstr("/nonexistent/head.urdf")));
  ModelAssembly same_name = kr5_with_head();
  same_name.attachments[1].name = "head";  // its carrier would be a second head_attach_joint
  EXPECT_THAT(error_of(same_name), HasSubstr("'head_attach_joint'"));
}

// The head URDF is eyehand's own head, cut out of the rig URDF: every link and joint it has
// is the rig's namesake, value for value, so the two cannot drift apart unnoticed.
TEST(Composition, ThePanTiltHeadIsTheRigsOwnHead) {
  const RobotModel head = load_urdf(kHeadUrdf, {{}, false});
  const RobotModel rig = load_urdf(test::kRigUrdf, {{}, false});
  EXPECT_EQ(head.links[head.root_link].name, "head_post");
  EXPECT_EQ(head.links.size(), 7u);
  for (const Link& l : head.links) {
    ASSERT_TRUE(rig.has_link(l.name)) << l.name;
    const Link& r = rig.link(l.name);
    ASSERT_EQ(l.inertial.has_value(), r.inertial.has_value()) << l.name;
    if (l.inertial) {
      EXPECT_EQ(l.inertial->mass, r.inertial->mass) << l.name;
      EXPECT_TRUE(l.inertial->inertia.isApprox(r.inertial->inertia, 0.0)) << l.name;
      EXPECT_TRUE(l.inertial->origin.isApprox(r.inertial->origin, 0.0)) << l.name;
    }
    ASSERT_EQ(l.visuals.size(), r.visuals.size()) << l.name;
    for (std::size_t v = 0; v < l.visuals.size(); ++v) {
      EXPECT_EQ(l.visuals[v].geometry.mesh_file, r.visuals[v].geometry.mesh_file) << l.name;
      EXPECT_TRUE(l.visuals[v].origin.isApprox(r.visuals[v].origin, 0.0)) << l.name;
      ASSERT_EQ(l.visuals[v].material.has_value(), r.visuals[v].material.has_value()) << l.name;
      if (l.visuals[v].material) {
        EXPECT_EQ(l.visuals[v].material->rgba, r.visuals[v].material->rgba) << l.name;
      }
    }
    ASSERT_EQ(l.collisions.size(), r.collisions.size()) << l.name;
    for (std::size_t c = 0; c < l.collisions.size(); ++c) {
      EXPECT_EQ(l.collisions[c].geometry.box_size, r.collisions[c].geometry.box_size) << l.name;
      EXPECT_EQ(l.collisions[c].geometry.radius, r.collisions[c].geometry.radius) << l.name;
      EXPECT_TRUE(l.collisions[c].origin.isApprox(r.collisions[c].origin, 0.0)) << l.name;
    }
  }
  for (const Joint& j : head.joints) {
    ASSERT_TRUE(rig.has_joint(j.name)) << j.name;
    const Joint& r = rig.joint(j.name);
    EXPECT_EQ(j.type, r.type) << j.name;
    EXPECT_EQ(head.links[j.parent_link].name, rig.links[r.parent_link].name) << j.name;
    EXPECT_EQ(head.links[j.child_link].name, rig.links[r.child_link].name) << j.name;
    EXPECT_TRUE(j.origin.isApprox(r.origin, 0.0)) << j.name;
    EXPECT_EQ(j.axis, r.axis) << j.name;
    EXPECT_EQ(j.lower, r.lower) << j.name;
    EXPECT_EQ(j.upper, r.upper) << j.name;
    EXPECT_EQ(j.effort, r.effort) << j.name;
    EXPECT_EQ(j.velocity, r.velocity) << j.name;
    EXPECT_EQ(j.damping, r.damping) << j.name;
  }
  // ... and everything below the rig's head post is in it.
  std::set<std::string> below{"head_post"};
  for (const Joint& j : rig.joints)
    if (below.count(rig.links[j.parent_link].name)) below.insert(rig.links[j.child_link].name);
  for (const std::string& l : below) EXPECT_TRUE(head.has_link(l)) << l;
}

}  // namespace
}  // namespace eyehand::model
