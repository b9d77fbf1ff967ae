#include "tools/protocols/pointing_teacher.h"

#include "tools/protocols/pointing_geometry.h"
#include "tests/assets.h"
#include "tests/protocols/shipped_robot.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace eyehand::protocols {
namespace {

class PointingTeacherTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { teacher_ = new PointingTeacher(test::shipped_robot(), test::shipped_teacher_config()); }
  static void TearDownTestSuite() {
    delete teacher_;
    teacher_ = nullptr;
  }
  static PointingTeacher* teacher_;
};
PointingTeacher* PointingTeacherTest::teacher_ = nullptr;

TEST_F(PointingTeacherTest, ShoulderWhereTheRigSaysAndFixed) {
  const PointingTeacher& t = *teacher_;
  EXPECT_NEAR((t.shoulder() - Eigen::Vector3d(0.042, 0, 1.35)).norm(), 0.0, 1e-9);
  // arm_joint_1 rolls the arm about an axis through the shoulder: the arm_link_2 frame
  // origin stays put whatever joint 1 does.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(t.kinematics().dof());
  q[t.kinematics().q_index(t.model().joint_index("arm_joint_1"))] = 1.1;
  const auto poses = t.kinematics().link_poses(q);
  EXPECT_NEAR((poses[t.model().link_index("arm_link_2")].translation() - t.shoulder()).norm(), 0.0, 1e-12);
}

// A rig that places the robot elsewhere (base: in the rig file) moves the teacher's
// shoulder and its solutions with it: the same joints reach the target moved by the base.
TEST_F(PointingTeacherTest, FollowsTheRigsBasePose) {
  auto moved = std::make_shared<model::RobotModel>(*test::shipped_robot());
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0.3, -0.2, 0.1);
  base.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  moved->world_T_root = base;
  const PointingTeacher shifted(moved, test::shipped_teacher_config());
  const PointingTeacher& t = *teacher_;
  EXPECT_NEAR((shifted.shoulder() - base * t.shoulder()).norm(), 0.0, 1e-12);
  Eigen::VectorXd q(7);
  q << 0.2, -0.3, 0.1, 0.9, 0.2, -0.1, 0.3;
  const Eigen::Vector3d target = t.hand_position(q);
  const TeacherSolution s = shifted.solve(base * target);
  ASSERT_TRUE(s.reached);
  EXPECT_LT((shifted.hand_position(s.joints) - base * target).norm(), 1e-3);
}

TEST_F(PointingTeacherTest, ReachesReachableTargetsWithinOneMillimetre) {
  const PointingTeacher& t = *teacher_;
  // Targets from postures the arm can take: forward kinematics of random joint vectors in
  // the middle of their ranges, so every target is reachable by construction.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0;
  for (int i = 0; i < 40 && tested < 20; ++i) {
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j) q[j] = 0.8 * u(rng);
    q[3] = 0.6 + 0.5 * u(rng);  // keep the elbow bent
    const Eigen::Vector3d target = t.hand_position(q);
    // Inside the sphere the teacher projects onto, so the target itself is the IK's aim.
    if ((target - t.shoulder()).norm() > t.config().reach_radius_m) continue;
    ++tested;
    const TeacherSolution s = t.solve(target);
    EXPECT_TRUE(s.reached);
    EXPECT_LT((s.hand - target).norm(), 1e-3) << "target " << target.transpose();
    EXPECT_NEAR((t.hand_position(s.joints) - s.hand).norm(), 0.0, 1e-12);
    EXPECT_TRUE((s.joints.array() >= t.lower_limits().array() - 1e-12).all());
    EXPECT_TRUE((s.joints.array() <= t.upper_limits().array() + 1e-12).all());
  }
  EXPECT_EQ(tested, 20);
}

TEST_F(PointingTeacherTest, PointsAtUnreachableTargetsInTheCube) {
  const PointingTeacher& t = *teacher_;
  const BallCube cube;
  std::mt19937_64 rng(11);
  const auto corners = cube.corners();
  std::vector<Eigen::Vector3d> targets(corners.begin(), corners.end());
  for (int i = 0; i < 20; ++i) targets.push_back(cube.draw(rng));
  for (const Eigen::Vector3d& target : targets) {
    const TeacherSolution s = t.solve(target);
    EXPECT_FALSE(s.reached);
    // On the reach sphere, on the line from the shoulder to the target.
    EXPECT_NEAR((s.hand - t.shoulder()).norm(), t.config().reach_radius_m, 1e-3) << target.transpose();
    EXPECT_LT(angle_at(t.shoulder(), s.hand, target), 0.1 * M_PI / 180.0) << target.transpose();
    EXPECT_NEAR(s.error_m, (target - t.shoulder()).norm() - (s.hand - t.shoulder()).norm(), 1e-3);
    EXPECT_LT(s.aim_error_m, 1e-3);
  }
}

TEST_F(PointingTeacherTest, SolutionIsAFunctionOfTheTarget) {
  const PointingTeacher& t = *teacher_;
  const Eigen::Vector3d target(1.4, -0.75, 1.35);
  const TeacherSolution a = t.solve(target), b = t.solve(target);
  EXPECT_EQ(a.joints, b.joints);
  // Walking through the cube along each axis in 5 mm steps, the posture moves by little:
  // the data set is a smooth map of the ball's position (no branch flips).
  const BallCube cube;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd previous;
    for (int i = 0; i <= 140; i += 2) {
      Eigen::Vector3d p = cube.centre();
      p[axis] = cube.lo[axis] + 0.005 * i;
      const Eigen::VectorXd q = t.solve(p).joints;
      if (previous.size()) {
        EXPECT_LT((q - previous).cwiseAbs().maxCoeff(), 0.05) << "axis " << axis << " at " << p.transpose();
      }
      previous = q;
    }
  }
}

TEST_F(PointingTeacherTest, FixatingHeadPostureLooksAtThePoint) {
  const PointingTeacher& t = *teacher_;
  const Eigen::Vector3d point(1.4, -0.75, 1.35);
  const Eigen::Vector3d posture = t.fixating_head_posture(point);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(t.kinematics().dof());
  q[t.kinematics().q_index(t.model().joint_index("head_pan_joint"))] = posture[0];
  q[t.kinematics().q_index(t.model().joint_index("head_tilt_joint"))] = posture[1];
  const Eigen::Isometry3d cam = t.kinematics().link_pose(q, t.model().link_index("camera_optical_frame"));
  const Eigen::Vector3d in_cam = cam.inverse() * point;  // optical: z forward
  EXPECT_NEAR(in_cam.x(), 0.0, 1e-7);  // the URDF writes pi/2 as 1.57079633
  EXPECT_NEAR(in_cam.y(), 0.0, 1e-7);
  EXPECT_GT(in_cam.z(), 1.0);
  EXPECT_NEAR(posture[2], 2 * std::atan(0.06 / in_cam.z()), 1e-12);
}

TEST(PointingTeacherConfigTest, RejectsBadConfigs) {
  PointingTeacherConfig c = test::shipped_teacher_config();
  c.home_posture.pop_back();
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_THROW(PointingTeacherConfig{}.validate(), std::invalid_argument);  // names nothing
  PointingTeacherConfig d = test::shipped_teacher_config();
  d.arm_joints[2] = "no_such_joint";
  EXPECT_THROW(PointingTeacher(test::shipped_robot(), d), std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::protocols
