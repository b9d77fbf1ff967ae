// The second paper's experiment on the iCub-like humanoid (assets/rigs/icub_like.yaml, its
// roles in experiments:): its eyes (version and tilt, the neck bowed at home) fixate the
// ball, its left arm's teacher takes its joints and shoulder from the roles, and the
// collection's stereo triangulation finds each ball where the simulator placed it.
#include "model/robot_model.h"
#include "rig/load.h"
#include "tools/protocols/experiment_roles.h"
#include "tools/protocols/pointing_data.h"
#include "tools/protocols/pointing_teacher.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace eyehand::protocols {
namespace {

const std::string kIcubLikeRigFile = std::string(EYEHAND_ASSETS_DIR) + "/rigs/icub_like.yaml";

// Within 3 % of the ball's distance from the eyes (the eyes' midpoint from the simulator's
// ground truth, where the collection holds them), for every sample.
TEST(IcubLikeExperiments, PointingCollectionTriangulatesTheBallWithin3PercentOfItsDistance) {
  const rig::RigConfig config = rig::rig_config_for(kIcubLikeRigFile);
  auto robot = std::make_shared<const model::RobotModel>(rig::load_model(config, false));
  const PointingTeacher teacher(robot, pointing_teacher_config(config, *robot));
  auto rig = rig::open_rig(kIcubLikeRigFile, 1);
  rig->activate();
  PointingCollectionConfig collection;
  collection.cube = rig_ball_cube(rig->config());
  collection.samples = 12;
  collection.test_samples = 2;
  collection.seed = 1;
  const PointingDataset data = collect_pointing_data(*rig, teacher, collection, false);
  rig::GroundTruth* truth = rig->ground_truth();
  ASSERT_NE(truth, nullptr);
  Eigen::Isometry3d left_eye, right_eye;
  ASSERT_TRUE(truth->link_pose(truth->left_camera_frame(), left_eye));
  ASSERT_TRUE(truth->link_pose(truth->right_camera_frame(), right_eye));
  rig->deactivate();
  const Eigen::Vector3d eyes = (left_eye.translation() + right_eye.translation()) / 2;
  ASSERT_EQ(data.size(), 12);
  ASSERT_TRUE(data.has_ball_truth());
  for (int i = 0; i < data.size(); ++i) {
    const Eigen::Vector3d ball = data.ball_true.row(i).transpose();
    const Eigen::Vector3d found = data.ball_triangulated.row(i).transpose();
    const double distance = (ball - eyes).norm();
    EXPECT_GT(distance, 0.8) << "sample " << i << ": the box is out of the arm's reach, in front of the eyes";
    EXPECT_LT((found - ball).norm(), 0.03 * distance)
        << "sample " << i << ": ball " << ball.transpose() << ", triangulated " << found.transpose();
  }
}

}  // namespace
}  // namespace eyehand::protocols
