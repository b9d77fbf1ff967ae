// The shipped rigs of robots that are not eyehand's own, in the simulator: the iCub-like
// humanoid (assets/rigs/icub_like.yaml) and the KR5 with eyehand's pan-tilt head
// (assets/rigs/kr5_pan_tilt.yaml). Their cameras render, vision's detector finds the red
// hand marker in both images where the pinhole projection of the marker's true position
// (the simulator's ground truth) puts it, and vision's triangulation recovers that position.
#include "model/kinematics.h"
#include "rig/load.h"
#include "vision/led_detector.h"
#include "vision/stereo_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace eyehand::protocols {
namespace {

const std::string kIcubRig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/icub_like.yaml";
const std::string kKr5Rig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/kr5_pan_tilt.yaml";

// Where a point given in the world projects in a camera of the rig's spec at `eye`
// (the optical frame's pose: z forward, x right, y down), written out here.
Eigen::Vector2d pinhole(const rig::StereoSpec& spec, const Eigen::Isometry3d& eye, const Eigen::Vector3d& world) {
  const Eigen::Vector3d p = eye.inverse() * world;
  return {spec.cx + spec.fx * p.x() / p.z(), spec.cy + spec.fy * p.y() / p.z()};
}

void expect_marker_seen(const std::string& rig_file, const std::string& marker, double depth_lo, double depth_hi) {
  SCOPED_TRACE(rig_file);
  auto rig = rig::open_rig(rig_file);
  rig->activate();
  rig::Observation obs;
  ASSERT_TRUE(rig->observe(obs));
  ASSERT_TRUE(obs.has_frame);
  rig::GroundTruth* truth = rig->ground_truth();
  ASSERT_NE(truth, nullptr);
  Eigen::Isometry3d marker_pose, left_eye, right_eye, centre;
  ASSERT_TRUE(truth->link_pose(marker, marker_pose));
  ASSERT_TRUE(truth->link_pose(truth->left_camera_frame(), left_eye));
  ASSERT_TRUE(truth->link_pose(truth->right_camera_frame(), right_eye));
  const rig::StereoSpec& spec = rig->stereo().spec();
  const vision::LedDetector detector;
  const vision::LedObservation left = detector.detect_full(obs.frame.left, vision::Led::kRed);
  const vision::LedObservation right = detector.detect_full(obs.frame.right, vision::Led::kRed);
  ASSERT_TRUE(left.seen && right.seen) << "the marker is not seen by both eyes";
  // The blob's centroid is the projection of the sphere's centre, to the ellipse's offset
  // off the axis and the rim's pixelisation.
  const Eigen::Vector3d p = marker_pose.translation();
  EXPECT_LT((left.pixel - pinhole(spec, left_eye, p)).norm(), 0.5) << left.pixel.transpose();
  EXPECT_LT((right.pixel - pinhole(spec, right_eye, p)).norm(), 0.5) << right.pixel.transpose();
  // The pair is parallel with the spec's baseline: triangulation finds the marker.
  const vision::StereoPoint point = vision::triangulate(spec, left.pixel, right.pixel);
  ASSERT_TRUE(point.valid()) << vision::to_string(point.status);
  centre = left_eye;
  centre.translation() = (left_eye.translation() + right_eye.translation()) / 2;
  const Eigen::Vector3d truth_in_centre = centre.inverse() * p;
  EXPECT_GT(truth_in_centre.z(), depth_lo);
  EXPECT_LT(truth_in_centre.z(), depth_hi);
  EXPECT_LT((point.position_m - truth_in_centre).norm(), 0.02 * truth_in_centre.z())
      << point.position_m.transpose() << " vs " << truth_in_centre.transpose();
  EXPECT_NEAR(spec.baseline_m, (left_eye.translation() - right_eye.translation()).norm(), 1e-9);
  rig->cleanup();
}

TEST(OtherRobots, TheIcubLikeEyesSeeTheLeftHandsMarkerAtHome) {
  expect_marker_seen(kIcubRig, "l_hand_marker", 0.25, 0.45);
}

TEST(OtherRobots, TheKr5sPanTiltHeadSeesTheMarkerOnItsFlange) {
  expect_marker_seen(kKr5Rig, "hand_marker", 1.2, 1.7);
}

// The iCub-like rig's pointing box is as its rig file says: out of the left arm's reach
// (every point farther from the shoulder than the marker can get), and, with the eyes on
// its centre (version and tilt found here by iteration, within their limits), every
// corner inside both images. Kinematics only.
TEST(OtherRobots, TheIcubLikePointingBoxIsOutOfReachAndInViewOfBothEyes) {
  const rig::RigConfig config = rig::rig_config_for(kIcubRig);
  ASSERT_TRUE(config.pointing_cube.has_value());
  const auto robot = std::make_shared<const model::RobotModel>(rig::load_model(config, false));
  const model::Kinematics kin(robot);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kin.dof());
  auto at = [&](const std::string& joint) -> double& { return q[kin.q_index(robot->joint_index(joint))]; };
  for (const auto& [joint, value] : config.home) at(joint) = value;
  const Eigen::Vector3d lo = config.pointing_cube->lo, hi = config.pointing_cube->hi;
  EXPECT_NEAR((hi - lo).minCoeff(), 0.70, 1e-9);
  EXPECT_NEAR((hi - lo).maxCoeff(), 0.70, 1e-9);
  // Reach: the marker's farthest from the shoulder centre, the arm straight (elbow at its
  // lower limit) in any shoulder posture.
  const int shoulder = robot->link_index("l_shoulder_2"), marker = robot->link_index("l_hand_marker");
  Eigen::VectorXd straight = q;
  straight[kin.q_index(robot->joint_index("l_elbow"))] = robot->joint("l_elbow").lower;
  const double reach = (kin.link_pose(straight, marker).translation() - kin.link_pose(straight, shoulder).translation()).norm();
  const Eigen::Vector3d s = kin.link_pose(q, shoulder).translation();
  EXPECT_GT((s.cwiseMax(lo).cwiseMin(hi) - s).norm(), reach + 0.3) << "the box's nearest point";
  // Fixate the centre: version turns the cyclopean line of sight about its own vertical
  // axis (positive to the right, image x), tilt about its horizontal one (positive up).
  const Eigen::Vector3d centre = (lo + hi) / 2;
  const int cyclopean = robot->link_index("cyclopean_optical_frame");
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d c = kin.link_pose(q, cyclopean).inverse() * centre;
    at("eyes_version") += std::atan2(c.x(), c.z());
    at("eyes_tilt") -= std::atan2(c.y(), std::hypot(c.x(), c.z()));
  }
  const Eigen::Vector3d c = kin.link_pose(q, cyclopean).inverse() * centre;
  EXPECT_LT(std::hypot(c.x(), c.y()) / c.z(), 1e-9) << "not fixated";
  for (const char* joint : {"eyes_version", "eyes_tilt"}) {
    EXPECT_GT(at(joint), robot->joint(joint).lower) << joint;
    EXPECT_LT(at(joint), robot->joint(joint).upper) << joint;
  }
  rig::StereoSpec spec;  // as the rig file states it
  const rig::Params& stereo = config.find("stereo")->params;
  spec.width = stereo.require<int>("width");
  spec.height = stereo.require<int>("height");
  spec.fx = stereo.require<double>("fx");
  spec.fy = stereo.require<double>("fy");
  spec.cx = stereo.require<double>("cx");
  spec.cy = stereo.require<double>("cy");
  for (const char* eye : {"l_eye_optical_frame", "r_eye_optical_frame"}) {
    const Eigen::Isometry3d pose = kin.link_pose(q, robot->link_index(eye));
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(), (corner & 4) ? hi.z() : lo.z());
      const Eigen::Vector2d uv = pinhole(spec, pose, p);
      EXPECT_TRUE(uv.x() > 10 && uv.x() < spec.width - 11 && uv.y() > 10 && uv.y() < spec.height - 11)
          << eye << " corner " << corner << " at " << uv.transpose();
    }
  }
}

// Both robots stand still at their home under gravity for a second, every joint held by
// the servo: masses, inertias and efforts that a physics engine can live with.
TEST(OtherRobots, BothRigsHoldTheirHomeUnderGravity) {
  for (const std::string& file : {kIcubRig, kKr5Rig}) {
    SCOPED_TRACE(file);
    auto rig = rig::open_rig(file);
    rig->activate();
    std::vector<std::vector<double>> start;
    for (const auto& g : rig->joint_group_names()) {
      rig::JointGroupState s;
      ASSERT_TRUE(rig->joint_group(g).read(s));
      start.push_back(s.position);
      ASSERT_TRUE(rig->joint_group(g).write(rig::JointCommand::position(s.position)));
    }
    for (int t = 0; t < 25; ++t) ASSERT_TRUE(rig->step()) << "tick " << t;
    const auto groups = rig->joint_group_names();
    for (std::size_t g = 0; g < groups.size(); ++g) {
      rig::JointGroupState s;
      ASSERT_TRUE(rig->joint_group(groups[g]).read(s));
      const auto& joints = rig->joint_group(groups[g]).spec().joints;
      for (std::size_t j = 0; j < joints.size(); ++j) EXPECT_NEAR(s.position[j], start[g][j], 0.01) << joints[j].name;
    }
    rig->cleanup();
  }
}

}  // namespace
}  // namespace eyehand::protocols
