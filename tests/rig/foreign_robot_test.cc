// Other people's robots on the simulated rig: public URDFs nobody here wrote (KUKA KR5,
// Barrett WAM, DRC-Hubo from Debian's dart-doc) load as a bare URDF or through a rig
// file that mounts a camera and places the base, hold their pose under gravity, track a
// step, and are seen by the rig file's camera where the geometry says.
#include "tests/rig/rig_test_support.h"

#include "model/kinematics.h"
#include "rig/backends/sim/camera_mount.h"
#include "model/robot_model.h"
#include "rig/load.h"
#include "sim/physics_world.h"
#include "sim/render/camera.h"
#include "sim/render/render_options.h"
#include "tests/assets.h"
#include "tests/temp_dir.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace eyehand::rig::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The WAM's meshes are package://herb_description/...: a package root named so.
class HerbDescriptionRoot {
 public:
  HerbDescriptionRoot() : dir_("herb_root") {
    fs::create_directory_symlink(fs::path(test::kWamUrdf).parent_path(), dir_.path() / "herb_description");
    setenv("EYEHAND_PACKAGE_PATH", dir_.path().c_str(), 1);
  }
  ~HerbDescriptionRoot() { unsetenv("EYEHAND_PACKAGE_PATH"); }

 private:
  TempDir dir_;
};

// The KR5 with a 320x240 stereo camera placed by `camera` (its mount keys).
std::string kr5_rig_yaml(const std::string& camera) {
  return kr5_yaml("  stereo: {backend: sim, width: 320, height: 240, fx: 300, fy: 300, cx: 159.5, cy: 119.5, " + camera + "}\n");
}

void expect_holds(Rig& rig, const std::string& robot) {
  rig.activate();
  std::map<std::string, std::vector<double>> start;
  for (const auto& g : rig.joint_group_names()) {
    JointGroupState s;
    ASSERT_TRUE(rig.joint_group(g).read(s));
    start[g] = s.position;
    ASSERT_TRUE(rig.joint_group(g).write(JointCommand::position(s.position)));
  }
  const int ticks = static_cast<int>(std::lround(5.0 / rig.tick_seconds()));
  for (int t = 0; t < ticks; ++t) {
    const Status step = rig.step();
    ASSERT_TRUE(step) << robot << " tick " << t << ": " << step.to_string();  // no watchdog trip
  }
  for (const auto& g : rig.joint_group_names()) {
    JointGroupState s;
    ASSERT_TRUE(rig.joint_group(g).read(s));
    const auto& joints = rig.joint_group(g).spec().joints;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      EXPECT_NEAR(s.position[j], start[g][j], 0.02) << robot << ": joint " << joints[j].name << " after 5 s";
    }
  }
  rig.cleanup();
}

TEST(ForeignRobot, ABareUrdfGetsOneGroupOfItsMovableJointsAndACameraThatSeesIt) {
  const RigConfig config = rig_config_for(test::kKr5Urdf);
  const ComponentConfig* arm = config.find("arm");
  ASSERT_NE(arm, nullptr);
  // Against the XML itself: the six revolute joints in document order.
  EXPECT_EQ(arm->params.require<std::vector<std::string>>("joints"),
            (std::vector<std::string>{"shoulder_yaw", "shoulder_pitch", "elbow_pitch", "elbow_roll", "wrist_pitch", "wrist_roll"}));
  EXPECT_EQ(config.find("head"), nullptr);
  ASSERT_NE(config.find("stereo"), nullptr);
  auto rig = open_rig(test::kKr5Urdf);
  rig->activate();
  Observation obs;
  ASSERT_TRUE(rig->observe(obs));
  EXPECT_TRUE(obs.has_frame);
  rig->cleanup();
}

// Every link origin of the robot projects into both images of the automatic pair, and
// the robot covers a good part of them (without the ground, every other pixel is the
// background colour).
TEST(ForeignRobot, TheAutomaticPairSeesTheWholeRobot) {
  Rig rig(config_from_text(kr5_rig_yaml("mount: auto")));
  rig.activate();
  Observation obs;
  ASSERT_TRUE(rig.observe(obs));
  ASSERT_TRUE(obs.has_frame);
  GroundTruth* truth = rig.ground_truth();
  const render::PinholeCamera camera(rig.stereo().spec());
  const render::RenderOptions defaults;
  const cv::Vec3b background(static_cast<unsigned char>(std::lround(255 * defaults.background_rgb.z())),
                             static_cast<unsigned char>(std::lround(255 * defaults.background_rgb.y())),
                             static_cast<unsigned char>(std::lround(255 * defaults.background_rgb.x())));
  for (const auto& [image, frame] : {std::pair{&obs.frame.left, truth->left_camera_frame()},
                                     std::pair{&obs.frame.right, truth->right_camera_frame()}}) {
    Eigen::Isometry3d eye;
    ASSERT_TRUE(truth->link_pose(frame, eye));
    for (const auto& link : rig.model()->links) {
      Eigen::Isometry3d pose;
      ASSERT_TRUE(truth->link_pose(link.name, pose));
      const auto uv = render::project(camera, eye, pose.translation());
      ASSERT_TRUE(uv.has_value()) << link.name;
      EXPECT_TRUE(uv->x() > 0 && uv->x() < camera.width - 1 && uv->y() > 0 && uv->y() < camera.height - 1)
          << link.name << " at " << uv->transpose();
    }
    int robot = 0;
    for (int r = 0; r < image->rows; ++r) {
      for (int c = 0; c < image->cols; ++c) robot += cv::norm(image->at<cv::Vec3b>(r, c), background, cv::NORM_INF) > 8;
    }
    EXPECT_GT(robot, image->total() / 50) << frame;
    EXPECT_LT(robot, image->total() / 2) << frame;
  }
  rig.cleanup();
}

TEST(ForeignRobot, AGroupWithoutJointsOnAForeignUrdfListsTheJointsItCouldHave) {
  const std::string yaml = "model: \"" + test::kKr5Urdf + "\"\nbackends:\n  sim: {}\ncomponents:\n  arm: {backend: sim}\n";
  Rig rig(config_from_text(yaml));
  EXPECT_THAT([&] { rig.configure(); },
              ::testing::ThrowsMessage<ConfigError>(AllOf(HasSubstr("components.arm.joints"), HasSubstr("shoulder_yaw"),
                                                          HasSubstr("wrist_roll"))));
}

TEST(ForeignRobot, ThreePublicRobotsHoldTheirPoseUnderGravityForFiveSeconds) {
  HerbDescriptionRoot herb;
  for (const std::string& urdf : {test::kKr5Urdf, test::kWamUrdf, test::kDrcHuboUrdf}) {
    auto rig = open_rig(urdf);
    expect_holds(*rig, urdf);
  }
  Rig upright(config_from_text(kr5_rig_yaml("mount: auto")));
  upright.configure();
  expect_holds(upright, "the KR5 on its base pose");
}

// Every loadable robot of the corpus (tests/tools/urdf_corpus_test.py has the broken
// ones): as a bare URDF it holds its pose for 5 s, and a camera declared only in a rig
// file sees it (without the ground, every pixel that is not the sky is the robot's).
TEST(ForeignRobot, EveryLoadableCorpusRobotHoldsAndIsSeenByARigFileCamera) {
  HerbDescriptionRoot herb;
  const render::RenderOptions defaults;
  const cv::Vec3b sky(static_cast<unsigned char>(std::lround(255 * defaults.background_rgb.z())),
                      static_cast<unsigned char>(std::lround(255 * defaults.background_rgb.y())),
                      static_cast<unsigned char>(std::lround(255 * defaults.background_rgb.x())));
  for (const char* name : {"KR5/KR5 sixx R650.urdf", "KR5/ground.urdf", "wam/wam.urdf", "drchubo/drchubo.urdf",
                                  "test/primitive_geometry.urdf", "test/joint_properties.urdf", "test/issue838.urdf"}) {
    const std::string urdf = test::kDartUrdfDir + "/" + name;
    auto bare = open_rig(urdf);
    expect_holds(*bare, urdf);
    Rig seen(config_from_text("model: \"" + urdf +
                              "\"\nbackends:\n  sim: {render: {ground: false}}\n"
                              "components:\n  stereo: {backend: sim, mount: auto, width: 160, height: 120}\n"));
    seen.activate();
    Observation obs;
    ASSERT_TRUE(seen.observe(obs)) << urdf;
    ASSERT_TRUE(obs.has_frame) << urdf;
    int robot = 0;
    for (int r = 0; r < obs.frame.left.rows; ++r) {
      for (int c = 0; c < obs.frame.left.cols; ++c) robot += cv::norm(obs.frame.left.at<cv::Vec3b>(r, c), sky, cv::NORM_INF) > 8;
    }
    EXPECT_GT(robot, static_cast<int>(obs.frame.left.total() / 100)) << urdf << ": the robot covers " << robot << " pixels";
    seen.cleanup();
  }
}

TEST(ForeignRobot, ThreePublicRobotsTrackAJointStep) {
  HerbDescriptionRoot herb;
  for (const std::string& urdf : {test::kKr5Urdf, test::kWamUrdf, test::kDrcHuboUrdf}) {
    auto rig = open_rig(urdf);
    rig->activate();
    JointGroup& arm = rig->joint_group("arm");
    JointGroupState s;
    ASSERT_TRUE(arm.read(s));
    // The first joint of the group, 0.1 rad toward the middle of its range. (Not a joint
    // that lifts the arm: the WAM's URDF states motor-side efforts, 1.8 N m at the
    // shoulder, which cannot hold the arm once it leans; the watchdog then stops the run.)
    const JointSpec& joint = arm.spec().joints[0];
    std::vector<double> target = s.position;
    target[0] += (joint.upper - s.position[0] > s.position[0] - joint.lower) ? 0.1 : -0.1;
    ASSERT_TRUE(arm.write(JointCommand::position(target)));
    for (int t = 0; t < 50; ++t) {  // 2 s
      const Status step = rig->step();
      ASSERT_TRUE(step) << urdf << " tick " << t << ": " << step.to_string();
    }
    ASSERT_TRUE(arm.read(s));
    EXPECT_NEAR(s.position[0], target[0], 0.01) << urdf << ": " << joint.name;
    for (std::size_t j = 0; j < target.size(); ++j) {
      if (j == 0) continue;
      EXPECT_NEAR(s.position[j], target[j], 0.02) << urdf << ": " << arm.spec().joints[j].name;
    }
    rig->cleanup();
  }
}

TEST(ForeignRobot, TheBasePosePlacesTheRobotForKinematicsAndPhysicsAlike) {
  Rig rig(config_from_text(kr5_rig_yaml("mount: auto")));
  rig.activate();
  const auto model = rig.model();
  GroundTruth* truth = rig.ground_truth();
  ASSERT_NE(truth, nullptr);
  // The base link by hand: base pose * the URDF's fixed world joint (y -0.5, roll -1.57).
  const Eigen::Isometry3d base = Eigen::Translation3d(0, 0, 0.5) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d joint = Eigen::Translation3d(0, -0.5, 0) * Eigen::AngleAxisd(-1.57, Eigen::Vector3d::UnitX());
  Eigen::Isometry3d physics_base;
  ASSERT_TRUE(truth->link_pose("base_link", physics_base));
  EXPECT_LT((physics_base.matrix() - (base * joint).matrix()).norm(), 1e-6);
  // Upright: the first joint's axis (base_link +z) points up.
  EXPECT_GT(physics_base.linear().col(2).z(), 0.999);
  // Kinematics of the rig's model agree with the physics at the rest pose.
  const model::Kinematics kin(model);
  const auto poses = kin.link_poses(Eigen::VectorXd::Zero(kin.dof()));
  for (std::size_t l = 0; l < poses.size(); ++l) {
    Eigen::Isometry3d p;
    ASSERT_TRUE(truth->link_pose(model->links[l].name, p));
    EXPECT_LT((p.translation() - poses[l].translation()).norm(), sim::PhysicsWorld::double_precision() ? 1e-6 : 1e-4)
        << model->links[l].name;
  }
  rig.cleanup();
}

TEST(ForeignRobot, AWorldMountedPairSeesAPointOnItsAxisAtTheDisparityOfItsBaseline) {
  // The pair 1 m from the point it looks at; the target LED placed there shows in each
  // eye at u = cx +- fx (B / 2) / Z, v = cy: mount, baseline and intrinsics together.
  Rig rig(config_from_text(kr5_rig_yaml("mount: {link: world, xyz: [1.0, -1.2, 0.9], look_at: [1.0, -0.2, 0.9]}, baseline: 0.1")));
  rig.activate();
  ASSERT_NE(rig.target_placer(), nullptr);
  ASSERT_TRUE(rig.target_placer()->place({1.0, -0.2, 0.9}));
  Observation obs;
  ASSERT_TRUE(rig.observe(obs));
  ASSERT_TRUE(obs.has_frame);
  const double expected_left = 159.5 + 300 * 0.05 / 1.0, expected_right = 159.5 - 300 * 0.05 / 1.0;
  for (const auto& [image, u] : {std::pair{&obs.frame.left, expected_left}, std::pair{&obs.frame.right, expected_right}}) {
    cv::Mat blue;
    cv::inRange(*image, cv::Scalar(150, 0, 0), cv::Scalar(255, 120, 90), blue);
    const cv::Moments m = cv::moments(blue, true);
    ASSERT_GT(m.m00, 5);
    EXPECT_NEAR(m.m10 / m.m00, u, 0.5);
    EXPECT_NEAR(m.m01 / m.m00, 119.5, 0.5);
  }
  // Ground truth names the mounted frames and puts them where the mount says.
  GroundTruth* truth = rig.ground_truth();
  Eigen::Isometry3d left, right;
  ASSERT_TRUE(truth->link_pose(truth->left_camera_frame(), left));
  ASSERT_TRUE(truth->link_pose(truth->right_camera_frame(), right));
  EXPECT_LT((left.translation() - Eigen::Vector3d(0.95, -1.2, 0.9)).norm(), 1e-9);  // looking along +y, right is +x
  EXPECT_LT((right.translation() - Eigen::Vector3d(1.05, -1.2, 0.9)).norm(), 1e-9);
  EXPECT_NEAR(rig.stereo().spec().baseline_m, 0.1, 1e-12);
  rig.cleanup();
}

TEST(ForeignRobot, ACameraMountedOnALinkMovesWithIt) {
  Rig rig(config_from_text(kr5_rig_yaml("mount: {link: palm, xyz: [0.1, 0, 0], rpy: [0, 1.5707963267948966, 0]}, baseline: 0.06")));
  rig.activate();
  GroundTruth* truth = rig.ground_truth();
  JointGroup& arm = rig.arm();
  ASSERT_TRUE(arm.write(JointCommand::position({0.5, 0.3, -0.4, 0.2, 0.6, 0.3})));
  for (int t = 0; t < 40; ++t) ASSERT_TRUE(rig.step());
  Eigen::Isometry3d palm, left, right;
  ASSERT_TRUE(truth->link_pose("palm", palm));
  ASSERT_TRUE(truth->link_pose(truth->left_camera_frame(), left));
  ASSERT_TRUE(truth->link_pose(truth->right_camera_frame(), right));
  // By hand: rpy (0, pi/2, 0) turns the optical z onto the palm's +x, its x onto -z.
  const Eigen::Vector3d centre = palm * Eigen::Vector3d(0.1, 0, 0);
  const Eigen::Vector3d eye_x = palm.linear() * Eigen::Vector3d(0, 0, -1);
  EXPECT_LT((left.translation() - (centre - 0.03 * eye_x)).norm(), 1e-9);
  EXPECT_LT((right.translation() - (centre + 0.03 * eye_x)).norm(), 1e-9);
  EXPECT_LT((left.linear().col(2) - palm.linear().col(0)).norm(), 1e-9);
  rig.cleanup();
}

TEST(ForeignRobot, BadMountsAreRefusedNamingTheKey) {
  for (const auto& [camera, key] : std::vector<std::pair<std::string, std::string>>{
           {"mount: {link: nowhere, xyz: [0, 0, 1], rpy: [0, 0, 0]}, baseline: 0.1", "mount.link"},
           {"mount: {link: world, xyz: [0, 0, 1]}, baseline: 0.1", "mount"},
           {"mount: {link: world, xyz: [0, 0, 1], look_at: [0, 0, 0]}, baseline: 0.1", "mount.look_at"},
           {"mount: {link: world, xyz: [0, 1], rpy: [0, 0, 0]}, baseline: 0.1", "mount.xyz"},
           {"mount: {link: world, xyz: [0, 0, 1], rpy: [0, 0, 0]}", "baseline"},
           {"mount: {link: world, xyz: [0, 0, 1], rpy: [0, 0, 0]}, baseline: -1", "baseline"},
           {"mount: sideways", "mount"},
           {"mount: auto, left_frame: palm", "mount"}}) {
    Rig rig(config_from_text(kr5_rig_yaml(camera)));
    EXPECT_THAT([&] { rig.configure(); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("components.stereo." + key)))
        << camera;
  }
  std::string bad_base = kr5_rig_yaml("mount: auto");
  bad_base.replace(bad_base.find("base: {xyz: [0, 0, 0.5]"), std::string("base: {xyz: [0, 0, 0.5]").size(), "base: {xyz: [0, 0]");
  EXPECT_THAT([&] { config_from_text(bad_base); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("base.xyz")));
}

TEST(ForeignRobot, ABasePoseIsRecordedAndReplayedWithTheRecording) {
  TempDir tmp("foreign_recording");
  {
    Rig rig(config_from_text(kr5_rig_yaml("mount: auto")));
    rig.record_to(tmp.path() / "rec");
    rig.activate();
    ASSERT_TRUE(rig.step());
    rig.cleanup();
  }
  const RigConfig replay = rig_config_for((tmp.path() / "rec").string());
  const RigConfig original = config_from_text(kr5_rig_yaml("mount: auto"));
  EXPECT_TRUE(replay.base.isApprox(original.base, 1e-15));
  EXPECT_FALSE(replay.base.isApprox(Eigen::Isometry3d::Identity(), 1e-3));
}

// The WAM's meshes are package://herb_description/...: a rig file's package_path finds
// them (relative to the rig file, no environment variable), for the sim backend, the
// rig's model and a recording's replay alike; without it the error names the package.
TEST(ForeignRobot, ARigFilesPackagePathFindsPackageMeshes) {
  TempDir tmp("foreign_packages");
  fs::create_directories(tmp.path() / "packages");
  fs::create_directory_symlink(fs::path(test::kWamUrdf).parent_path(), tmp.path() / "packages" / "herb_description");
  auto rig_text = [](const std::string& package_path) {
    return "name: wam\nmodel: " + test::kWamUrdf + "\n" + package_path +
           "backends:\n  sim: {render: {ground: false}}\n"
           "components:\n"
           "  arm: {backend: sim, joints: [/j1, /j2, /j3, /j4, /j5, /j6, /j7]}\n"
           "  stereo: {backend: sim, mount: auto, width: 160, height: 120, fx: 150, fy: 150}\n";
  };
  std::ofstream(tmp.path() / "wam.yaml") << rig_text("package_path: [packages]\n");
  std::ofstream(tmp.path() / "bare.yaml") << rig_text("");
  ASSERT_EQ(getenv("EYEHAND_PACKAGE_PATH"), nullptr);
  {
    const RigConfig config = load_rig_config(tmp.path() / "wam.yaml");
    ASSERT_EQ(config.package_path.size(), 1u);
    EXPECT_EQ(config.package_path[0], tmp.path() / "packages");
    EXPECT_GT(load_model(config).links.size(), 7u);
    Rig rig(config);
    rig.record_to(tmp.path() / "rec");
    rig.activate();
    const auto step = rig.step();
    ASSERT_TRUE(step) << step.to_string();
    Observation obs;
    ASSERT_TRUE(rig.observe(obs));
    EXPECT_TRUE(obs.has_frame);
    rig.cleanup();
  }
  const RigConfig replay = rig_config_for((tmp.path() / "rec").string());
  ASSERT_EQ(replay.package_path.size(), 1u);
  EXPECT_NO_THROW(load_model(replay));
  EXPECT_THAT([&] { load_model(load_rig_config(tmp.path() / "bare.yaml")); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("herb_description")));
}

}  // namespace
}  // namespace eyehand::rig::testing
