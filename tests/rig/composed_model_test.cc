// A rig file's attach: (rig/rig_config.h): further URDFs composed into the rig's model,
// read with their paths and poses, refused by name when wrong, and kept by recordings.
#include "tests/rig/rig_test_support.h"

#include "model/composition.h"
#include "model/kinematics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <vector>

namespace eyehand::rig::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kAssets = EYEHAND_ASSETS_DIR;

// The KR5 with eyehand's head on the world and a marker on its palm.
std::string kr5_attach_yaml(const std::string& extra = "") {
  return "model: \"" + test::kKr5Urdf +
         "\"\n"
         "base: {xyz: [0, 0, 0.5], rpy: [1.5707963267948966, 0, 0]}\n"
         "attach:\n"
         "  head: {model: " + kAssets + "/urdf/pan_tilt_head.urdf, parent: world, xyz: [0.45, -1.25, 0], rpy: [0, 0, 1.65]}\n"
         "  hand: {model: ../urdf/hand_marker.urdf, parent: palm, xyz: [0.042, 0, 0]}\n" +
         extra + mock_rig_yaml();
}

RigConfig from_assets_rigs(const std::string& yaml) {
  return parse_rig_config(yaml, "composed.yaml", kAssets + "/rigs");  // relative paths from assets/rigs
}

TEST(ComposedModel, AttachIsReadInFileOrderWithItsPathsAndPoses) {
  const RigConfig config = from_assets_rigs(kr5_attach_yaml());
  ASSERT_EQ(config.attachments.size(), 2u);
  const model::Attachment& head = config.attachments[0];
  const model::Attachment& hand = config.attachments[1];
  EXPECT_EQ(head.name, "head");
  EXPECT_EQ(head.parent, "world");
  EXPECT_EQ(head.urdf, std::filesystem::path(kAssets + "/urdf/pan_tilt_head.urdf").lexically_normal());
  EXPECT_TRUE(head.parent_T_root.translation().isApprox(Eigen::Vector3d(0.45, -1.25, 0)));
  EXPECT_NEAR(Eigen::AngleAxisd(head.parent_T_root.linear()).angle(), 1.65, 1e-12);
  EXPECT_THAT(head.label, AllOf(HasSubstr("composed.yaml:"), HasSubstr("attach.head")));
  EXPECT_EQ(hand.urdf, std::filesystem::path(kAssets + "/urdf/hand_marker.urdf").lexically_normal()) << "relative to the rig file";
  EXPECT_EQ(hand.parent, "palm");
  EXPECT_TRUE(hand.parent_T_root.linear().isApprox(Eigen::Matrix3d::Identity()));
  // The rig's model is the composition.
  const model::RobotModel robot = load_model(config, false);
  EXPECT_TRUE(robot.has_joint("head_pan_joint"));
  EXPECT_TRUE(robot.has_link("hand_marker"));
  EXPECT_TRUE(robot.has_joint("shoulder_yaw"));
}

// The shipped KR5 rig's head stands where its file says: the post's foot at the attach
// pose (read here from the YAML itself), the cameras' centre 1.55 m above it.
TEST(ComposedModel, TheKr5RigsHeadStandsWhereItsFileSays) {
  const std::string file = kAssets + "/rigs/kr5_pan_tilt.yaml";
  const YAML::Node head = YAML::LoadFile(file)["attach"]["head"];
  ASSERT_EQ(head["parent"].as<std::string>(), "world");
  const auto xyz = head["xyz"].as<std::vector<double>>(), rpy = head["rpy"].as<std::vector<double>>();
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  expected.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX())).toRotationMatrix();
  const model::Kinematics kin(std::make_shared<const model::RobotModel>(load_model(rig_config_for(file), false)));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kin.dof());
  EXPECT_TRUE(kin.link_pose(zero, kin.model().link_index("head_post")).isApprox(expected, 1e-12));
  const Eigen::Isometry3d centre = kin.link_pose(zero, kin.model().link_index("camera_optical_frame"));
  EXPECT_LT((centre.translation() - (expected * Eigen::Vector3d(0, 0, 1.55))).norm(), 1e-9);
  EXPECT_LT((centre.linear().col(2) - expected.linear().col(0)).norm(), 1e-8) << "pan = tilt = 0 looks along the post's +x";
}

std::string parse_error(const std::string& yaml) {
  try {
    const RigConfig config = from_assets_rigs(yaml);
    load_model(config, false);
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return "";
}

TEST(ComposedModel, BadAttachmentsAndNameClashesNameTheirKey) {
  EXPECT_THAT(parse_error("attach: {head: {model: ../urdf/pan_tilt_head.urdf}}\n" + mock_rig_yaml()),
              AllOf(HasSubstr("attach"), HasSubstr("model:")));  // nothing to attach to
  EXPECT_THAT(parse_error(kr5_attach_yaml("  tail: {parent: palm}\n")), HasSubstr("attach.tail.model"));
  EXPECT_THAT(parse_error(kr5_attach_yaml("  tail: {model: ../urdf/hand_marker.urdf, parent: palm, yaw: 1}\n")),
              AllOf(HasSubstr("attach.tail.yaw"), HasSubstr("unknown key")));
  EXPECT_THAT(parse_error(kr5_attach_yaml("  tail: {model: ../urdf/hand_marker.urdf, xyz: [0, 0]}\n")), HasSubstr("attach.tail.xyz"));
  EXPECT_THAT(parse_error(kr5_attach_yaml("  tail: {model: ../urdf/no_such.urdf}\n")), AllOf(HasSubstr("attach.tail"), HasSubstr("no_such.urdf")));
  EXPECT_THAT(parse_error(kr5_attach_yaml("  tail: {model: ../urdf/hand_marker.urdf, parent: flange}\n")),
              AllOf(HasSubstr("composed.yaml:"), HasSubstr("attach.tail"), HasSubstr("'flange'")));
  // eyehand's own rig has a head already: a rig file attaching the head URDF to it is
  // refused, naming the key, the clashing name and both files.
  const std::string yaml = "model: ../urdf/eyehand_rig.urdf\nattach:\n  second_head: {model: ../urdf/pan_tilt_head.urdf}\n" + mock_rig_yaml();
  EXPECT_THAT(parse_error(yaml), AllOf(HasSubstr("composed.yaml:3: attach.second_head"), HasSubstr("link 'head_post'"),
                                       HasSubstr("pan_tilt_head.urdf"), HasSubstr("eyehand_rig.urdf")));
}

TEST(ComposedModel, ARecordingReplaysWithTheComposedModel) {
  TempDir tmp("composed_recording");
  const auto dir = tmp.path() / "recording";
  // A mock head and camera: the mock's default arm joints are eyehand's, not the KR5's,
  // and the rig refuses joints its model lacks.
  const RigConfig config = from_assets_rigs(kr5_attach_yaml().substr(0, kr5_attach_yaml().find("name: test-mock")) +
                                            "name: composed\nseed: 7\ntick: 0.04\ncomponents:\n"
                                            "  head: {backend: mock, joints: [head_pan_joint, head_tilt_joint], lower: [-1, -1], upper: [1, 1]}\n"
                                            "  stereo: {backend: mock, width: 160, height: 120, fx: 171.5, fy: 171.5}\n");
  {
    Rig rig(config);
    rig.record_to(dir);
    rig.activate();
    ASSERT_TRUE(rig.step());
    rig.cleanup();
  }
  const RigConfig replay = rig_config_for(dir.string());
  ASSERT_EQ(replay.attachments.size(), config.attachments.size());
  for (std::size_t i = 0; i < replay.attachments.size(); ++i) {
    EXPECT_EQ(replay.attachments[i].name, config.attachments[i].name);
    EXPECT_EQ(replay.attachments[i].urdf, config.attachments[i].urdf);
    EXPECT_EQ(replay.attachments[i].parent, config.attachments[i].parent);
    EXPECT_TRUE(replay.attachments[i].parent_T_root.isApprox(config.attachments[i].parent_T_root, 0.0));
  }
  // The replayed rig's kinematics are the recorded rig's, the head included.
  const model::Kinematics recorded(std::make_shared<const model::RobotModel>(load_model(config, false)));
  const model::Kinematics replayed(open_rig(dir.string())->model());
  ASSERT_EQ(replayed.dof(), recorded.dof());
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(recorded.dof(), 0.3);
  const int camera = recorded.model().link_index("camera_optical_frame");
  EXPECT_TRUE(replayed.link_pose(q, replayed.model().link_index("camera_optical_frame")).isApprox(recorded.link_pose(q, camera), 0.0));
}

}  // namespace
}  // namespace eyehand::rig::testing
