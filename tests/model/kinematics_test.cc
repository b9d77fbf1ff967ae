#include "model/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace eyehand::model {
namespace {

std::vector<std::string> test_models() {
  std::vector<std::string> files = {std::string(EYEHAND_TEST_FIXTURES) + "/model/eyehand_test_arm/urdf/test_arm.urdf"};
  const std::string rig = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";
  if (std::filesystem::exists(rig)) files.push_back(rig);
  return files;
}

// Random q inside the limits (continuous joints in [-pi, pi]), shrunk by `margin` (rad or m).
Eigen::VectorXd random_q(const Kinematics& k, std::mt19937_64& rng, double margin = 0.0) {
  Eigen::VectorXd q(k.dof());
  for (int i = 0; i < k.dof(); ++i) {
    double lo = std::isfinite(k.lower_limits()[i]) ? k.lower_limits()[i] : -M_PI;
    double hi = std::isfinite(k.upper_limits()[i]) ? k.upper_limits()[i] : M_PI;
    const double m = std::min(margin, 0.25 * (hi - lo));
    q[i] = std::uniform_real_distribution<double>(lo + m, hi - m)(rng);
  }
  return q;
}

TEST(Kinematics, TwoLinkPlanarArmMatchesTheClosedForm) {
  const std::string xml = R"(<robot name="planar">
    <link name="base"/><link name="a"/><link name="b"/><link name="tip"/>
    <joint name="j0" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
      <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.4 0 0"/>
      <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="slide" type="prismatic"><parent link="b"/><child link="tip"/><origin xyz="0.3 0 0"/>
      <axis xyz="1 0 0"/><limit lower="0" upper="0.2" effort="1" velocity="1"/></joint></robot>)";
  // Built from a temporary: the kinematics shares the model's ownership.
  const Kinematics k(std::make_shared<const RobotModel>(parse_urdf(xml, "/", "planar")));
  const Eigen::Vector3d q(0.3, -0.7, 0.05);
  const double reach = 0.3 + q[2];
  const Eigen::Vector3d expected(0.4 * std::cos(q[0]) + reach * std::cos(q[0] + q[1]),
                                 0.4 * std::sin(q[0]) + reach * std::sin(q[0] + q[1]), 0.0);
  const int tip = k.model().link_index("tip");
  EXPECT_TRUE(k.link_pose(q, tip).translation().isApprox(expected, 1e-12));
  EXPECT_NEAR(Eigen::AngleAxisd(k.link_pose(q, tip).linear()).angle(), std::abs(q[0] + q[1]), 1e-12);
  EXPECT_EQ(k.chain(tip), (std::vector<int>{0, 1, 2}));
}

class KinematicsOnModel : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    ModelLoadOptions options;
    options.load_meshes = false;
    kin_ = std::make_unique<Kinematics>(std::make_shared<const RobotModel>(load_urdf(GetParam(), options)));
    led_ = kin_->model().link_index("hand_led");
  }
  std::unique_ptr<Kinematics> kin_;
  int led_ = -1;
};

TEST_P(KinematicsOnModel, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(7);
  const Eigen::Vector3d point(0.01, -0.02, 0.03);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_q(*kin_, rng, 0.01);
    const auto jac = kin_->jacobian(q, led_, point);
    const double h = 1e-6;
    for (int i = 0; i < kin_->dof(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d tp = kin_->link_pose(qp, led_), tm = kin_->link_pose(qm, led_);
      const Eigen::Vector3d linear = (tp * point - tm * point) / (2 * h);
      // Angular velocity from the rotation difference: R+ R-^T = exp([w] 2h).
      const Eigen::AngleAxisd d(tp.linear() * tm.linear().transpose());
      const Eigen::Vector3d angular = d.axis() * d.angle() / (2 * h);
      EXPECT_LT((jac.col(i).head<3>() - linear).norm(), 1e-6) << "joint " << i;
      EXPECT_LT((jac.col(i).tail<3>() - angular).norm(), 1e-6) << "joint " << i;
    }
  }
}

TEST_P(KinematicsOnModel, JacobianColumnsOffThePathAreZero) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(kin_->dof());
  const auto jac = kin_->jacobian(q, led_, Eigen::Vector3d::Zero());
  const auto chain = kin_->chain(led_);
  for (int i = 0; i < kin_->dof(); ++i) {
    if (std::find(chain.begin(), chain.end(), i) == chain.end()) {
      EXPECT_EQ(jac.col(i).norm(), 0.0);
    }
  }
}

TEST_P(KinematicsOnModel, IkReachesRandomReachableTargets) {
  std::mt19937_64 rng(11);
  const auto chain = kin_->chain(led_);
  IkOptions options;
  options.tolerance = 1e-4;
  options.max_iterations = 500;
  int converged = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q_goal = random_q(*kin_, rng, 0.2);
    const Eigen::Vector3d target = kin_->point_position(q_goal, led_, Eigen::Vector3d::Zero());
    // Start from a nearby posture, as a controller tracking a moving target would.
    Eigen::VectorXd q0 = q_goal;
    for (int i : chain) q0[i] += std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
    const IkResult r = kin_->solve_position_ik(kin_->clamp(q0), led_, Eigen::Vector3d::Zero(), target, chain, options);
    const Eigen::Vector3d reached = kin_->point_position(r.q, led_, Eigen::Vector3d::Zero());
    EXPECT_LT((reached - target).norm(), 1e-3) << "trial " << trial;
    EXPECT_NEAR(r.error, (reached - target).norm(), 1e-12);
    EXPECT_TRUE((r.q.array() >= kin_->lower_limits().array()).all());
    EXPECT_TRUE((r.q.array() <= kin_->upper_limits().array()).all());
    converged += r.converged;
  }
  EXPECT_EQ(converged, 20);
}

TEST_P(KinematicsOnModel, IkOnAnUnreachableTargetPointsTheArmAtIt) {
  const auto chain = kin_->chain(led_);
  ASSERT_GE(chain.size(), 2u);
  // The shoulder: where the arm's first two joint axes meet (origin of the second
  // movable joint's child frame).
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(kin_->dof(), 0.1).cwiseMax(kin_->lower_limits()).cwiseMin(kin_->upper_limits());
  int shoulder_link = -1;
  for (int j : kin_->model().movable_joints()) {
    if (kin_->q_index(j) == chain[1]) shoulder_link = kin_->model().joints[j].child_link;
  }
  const Eigen::Vector3d shoulder = kin_->link_pose(q0, shoulder_link).translation();
  double reach = 0;
  for (int l = led_; kin_->model().links[l].parent_joint >= 0; l = kin_->model().joints[kin_->model().links[l].parent_joint].parent_link) {
    reach += kin_->model().joints[kin_->model().links[l].parent_joint].origin.translation().norm();
  }
  for (const Eigen::Vector3d& direction : {Eigen::Vector3d(1, 0.5, 0.3), Eigen::Vector3d(-0.2, -1, 0.6)}) {
    const Eigen::Vector3d target = shoulder + 2.0 * reach * direction.normalized();
    const IkResult r = kin_->solve_position_ik(q0, led_, Eigen::Vector3d::Zero(), target, chain, {});
    EXPECT_FALSE(r.converged);
    const Eigen::Vector3d hand = kin_->point_position(r.q, led_, Eigen::Vector3d::Zero());
    const double angle = std::acos(std::clamp((hand - shoulder).normalized().dot((target - shoulder).normalized()), -1.0, 1.0));
    EXPECT_LT(angle, 2.0 * M_PI / 180.0) << "hand " << hand.transpose() << " target " << target.transpose();
  }
}

TEST_P(KinematicsOnModel, RejectsWrongSizes) {
  EXPECT_THROW(kin_->link_poses(Eigen::VectorXd::Zero(kin_->dof() + 1)), std::invalid_argument);
  EXPECT_THROW(kin_->link_pose(Eigen::VectorXd::Zero(kin_->dof()), -1), std::invalid_argument);
  IkOptions bad;
  bad.tolerance = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  EXPECT_NO_THROW(IkOptions{}.validate());
}

INSTANTIATE_TEST_SUITE_P(Models, KinematicsOnModel, ::testing::ValuesIn(test_models()),
                         [](const auto& info) { return std::filesystem::path(info.param).stem().string(); });

}  // namespace
}  // namespace eyehand::model
