// The iCub-like robot (assets/urdf/icub_like/) against the iCub's published kinematics: the
// Denavit-Hartenberg tables of its arms and eyes, typed here from the iCub documentation
// ("iCub Forward Kinematics - Arms", left and right arm v1; "- Head", V1) and composed in
// the test by the DH rule, not by the URDF. The generated assets are what their
// generators write.
#include "model/kinematics.h"
#include "model/robot_model.h"
#include "tests/assets.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace eyehand::model {
namespace {

const std::string kIcubUrdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/icub_like/icub_like.urdf";
constexpr double kDeg = M_PI / 180.0;

// One DH row as the iCub tables give it: a, d (mm), alpha (rad), theta = offset + q (deg).
struct DhRow {
  const char* joint;
  double a_mm, d_mm, alpha, offset_deg;
};

// Left arm v1: torso pitch, roll, yaw, then the seven arm joints.
const std::vector<DhRow> kLeftArm = {
    {"torso_pitch", 32, 0, M_PI / 2, 0},           {"torso_roll", 0, -5.5, M_PI / 2, -90},
    {"torso_yaw", 23.3647, -143.3, -M_PI / 2, 105}, {"l_shoulder_pitch", 0, 107.74, -M_PI / 2, 90},
    {"l_shoulder_roll", 0, 0, M_PI / 2, -90},       {"l_shoulder_yaw", 15, 152.28, -M_PI / 2, 75},
    {"l_elbow", -15, 0, M_PI / 2, 0},               {"l_wrist_prosup", 0, 137.3, M_PI / 2, -90},
    {"l_wrist_pitch", 0, 0, M_PI / 2, 90},          {"l_wrist_yaw", 62.5, -16, 0, 0}};
// Right arm v1 (its last row's +180 deg is the table's "(-25 -> 25) + 180").
const std::vector<DhRow> kRightArm = {
    {"torso_pitch", 32, 0, M_PI / 2, 0},             {"torso_roll", 0, -5.5, M_PI / 2, -90},
    {"torso_yaw", -23.3647, -143.3, M_PI / 2, -105}, {"r_shoulder_pitch", 0, -107.74, M_PI / 2, -90},
    {"r_shoulder_roll", 0, 0, -M_PI / 2, -90},       {"r_shoulder_yaw", -15, -152.28, -M_PI / 2, -105},
    {"r_elbow", 15, 0, M_PI / 2, 0},                 {"r_wrist_prosup", 0, -137.3, M_PI / 2, -90},
    {"r_wrist_pitch", 0, 0, M_PI / 2, 90},           {"r_wrist_yaw", 62.5, 16, 0, 180}};
// Head V1, the left eye (the right eye's eyes_tilt row has d = +34 mm); the last row is the
// eye's own pan.
std::vector<DhRow> eye(double tilt_d_mm) {
  return {{"torso_pitch", 32, 0, M_PI / 2, 0},       {"torso_roll", 0, -5.5, M_PI / 2, -90},
          {"torso_yaw", 2.31, -193.3, -M_PI / 2, -90}, {"neck_pitch", 33, 0, M_PI / 2, 90},
          {"neck_roll", 0, 1, -M_PI / 2, -90},       {"neck_yaw", -54, 82.5, -M_PI / 2, 90},
          {"eyes_tilt", 0, tilt_d_mm, -M_PI / 2, 0}, {"eye_pan", 0, 0, M_PI / 2, -90}};
}

// T_Ro0: the DH base in the iCub's root frame.
Eigen::Isometry3d dh_base() {
  Eigen::Matrix4d m;
  m << 0, -1, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0, 0, 1;
  return Eigen::Isometry3d(m);
}

// The standard DH transform of one row, written out element by element.
Eigen::Isometry3d dh(const DhRow& r, double q) {
  const double th = r.offset_deg * kDeg + q, a = r.a_mm / 1000, d = r.d_mm / 1000;
  const double ct = std::cos(th), st = std::sin(th), ca = std::cos(r.alpha), sa = std::sin(r.alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1;
  return Eigen::Isometry3d(m);
}

Eigen::Isometry3d dh_chain(const std::vector<DhRow>& rows, const std::vector<double>& q) {
  Eigen::Isometry3d t = dh_base();
  for (std::size_t i = 0; i < rows.size(); ++i) t = t * dh(rows[i], q[i]);
  return t;
}

class IcubLike : public ::testing::Test {
 protected:
  IcubLike() : kin_(std::make_shared<const RobotModel>(load_urdf(kIcubUrdf))), model_(kin_.model()) {}

  int q_index(const std::string& joint) const { return kin_.q_index(model_.joint_index(joint)); }
  // A random posture within the joint limits.
  Eigen::VectorXd random_q(std::mt19937& rng) const {
    Eigen::VectorXd q(kin_.dof());
    for (int i = 0; i < q.size(); ++i)
      q[i] = std::uniform_real_distribution<double>(kin_.lower_limits()[i], kin_.upper_limits()[i])(rng);
    return q;
  }
  // The root frame's pose in the world and `link` in the root frame.
  Eigen::Isometry3d in_root(const Eigen::VectorXd& q, const std::string& link) const {
    return kin_.link_pose(q, model_.link_index("root_link")).inverse() * kin_.link_pose(q, model_.link_index(link));
  }
  std::vector<double> values(const Eigen::VectorXd& q, const std::vector<DhRow>& rows) const {
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(std::string(r.joint) == "eye_pan" ? 0.0 : q[q_index(r.joint)]);
    return out;
  }

  Kinematics kin_;
  const RobotModel& model_;
};

TEST_F(IcubLike, BothArmsFollowThePublishedDhTables) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_q(rng);
    for (const auto& [rows, hand] : {std::pair{&kLeftArm, "l_hand_dh_frame"}, std::pair{&kRightArm, "r_hand_dh_frame"}}) {
      const Eigen::Isometry3d expected = dh_chain(*rows, values(q, *rows));
      const Eigen::Isometry3d actual = in_root(q, hand);
      EXPECT_LT((actual.translation() - expected.translation()).norm(), 1e-9) << hand << " trial " << trial;
      EXPECT_LT((actual.linear() - expected.linear()).norm(), 1e-9) << hand << " trial " << trial;
    }
  }
}

// At version 0 each eye is the table's eye; with version V and vergence joints at g each,
// each eye looks where the iCub's would at L = V + g, R = V - g (the same rotation), and
// sits 2 x 34 mm x sin(V / 2) from where the iCub's would (it swings about the midpoint).
TEST_F(IcubLike, TheEyesFollowThePublishedTablesAndTheVersionVergenceMapping) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = random_q(rng);
    const double version = trial == 0 ? 0.0 : q[q_index("eyes_version")];
    const double g = trial == 0 ? 0.0 : q[q_index("l_eye_vergence")];
    q[q_index("eyes_version")] = version;
    q[q_index("l_eye_vergence")] = g;
    q[q_index("r_eye_vergence")] = g;
    for (const auto& [d_mm, frame, pan] : {std::tuple{-34.0, "l_eye_optical_frame", version + g},
                                           std::tuple{34.0, "r_eye_optical_frame", version - g}}) {
      const auto rows = eye(d_mm);
      std::vector<double> v = values(q, rows);
      v.back() = pan;
      const Eigen::Isometry3d expected = dh_chain(rows, v);
      const Eigen::Isometry3d actual = in_root(q, frame);
      EXPECT_LT((actual.linear() - expected.linear()).norm(), 1e-9) << frame << " trial " << trial;
      EXPECT_NEAR((actual.translation() - expected.translation()).norm(), 2 * 0.034 * std::abs(std::sin(version / 2)), 1e-9)
          << frame << " trial " << trial;
    }
    // The cyclopean frame is midway, and looks along the mean line of sight.
    const Eigen::Isometry3d left = in_root(q, "l_eye_optical_frame"), right = in_root(q, "r_eye_optical_frame");
    const Eigen::Isometry3d centre = in_root(q, "cyclopean_optical_frame");
    EXPECT_LT((centre.translation() - (left.translation() + right.translation()) / 2).norm(), 1e-12);
    EXPECT_NEAR((left.translation() - right.translation()).norm(), 0.068, 1e-12);  // the 68 mm baseline
    if (g == 0) {
      EXPECT_LT((left.linear() - centre.linear()).norm(), 1e-12) << "vergence 0: a parallel pair";
    }
  }
}

// The iKin ranges (iKinFwd.cpp, iCubArm and iCubEye version 1), in degrees.
TEST_F(IcubLike, JointRangesAreTheIcubs) {
  const std::vector<std::tuple<const char*, double, double>> ranges = {
      {"torso_pitch", -22, 84},       {"torso_roll", -39, 39},     {"torso_yaw", -59, 59},
      {"l_shoulder_pitch", -95.5, 5}, {"l_shoulder_roll", 0, 160.8}, {"l_shoulder_yaw", -37, 100},
      {"l_elbow", 5.5, 106},          {"l_wrist_prosup", -50, 50}, {"l_wrist_pitch", -65, 10},
      {"l_wrist_yaw", -25, 25},       {"r_elbow", 5.5, 106},       {"neck_pitch", -40, 30},
      {"neck_roll", -70, 60},         {"neck_yaw", -55, 55},       {"eyes_tilt", -35, 15},
      {"eyes_version", -50, 50}};
  for (const auto& [joint, lo, hi] : ranges) {
    EXPECT_NEAR(model_.joint(joint).lower, lo * kDeg, 1e-10) << joint;
    EXPECT_NEAR(model_.joint(joint).upper, hi * kDeg, 1e-10) << joint;
  }
  EXPECT_EQ(kin_.dof(), 3 + 7 + 7 + 3 + 4) << "torso, two arms, neck, eyes";
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The generated URDFs in the tree are what their generators write now (deterministic
// Python standard library, run with Debian's python3).
TEST(GeneratedAssets, AreWhatTheirGeneratorsWrite) {
  const eyehand::testing::TempDir dir("generated");
  const std::string assets = EYEHAND_ASSETS_DIR;
  for (const auto& [script, output] : {std::pair{"/urdf/icub_like/generate_icub_like.py", "/urdf/icub_like/icub_like.urdf"},
                                       std::pair{"/urdf/extract_pan_tilt_head.py", "/urdf/pan_tilt_head.urdf"}}) {
    const std::filesystem::path fresh = dir.path() / std::filesystem::path(output).filename();
    const std::string command = "/usr/bin/python3 '" + assets + script + "' '" + fresh.string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    EXPECT_EQ(read(fresh), read(assets + output)) << output << " is not what " << script << " writes: run it";
  }
}

}  // namespace
}  // namespace eyehand::model
