#include "rig/backends/mock/mock_world.h"

#include <cmath>

namespace eyehand::rig::mock {

namespace {
Eigen::Vector3d vec3(const Params& p, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!p.has(key)) {
    p.accept(key);
    return fallback;
  }
  const auto v = p.require<std::vector<double>>(key);
  if (v.size() != 3) p.fail(key, "expected [x, y, z] in m, got " + std::to_string(v.size()) + " numbers");
  return {v[0], v[1], v[2]};
}
}  // namespace

WorldOptions WorldOptions::read(const Params& p) {
  WorldOptions o;
  o.shoulder = vec3(p, "shoulder", o.shoulder);
  o.head = vec3(p, "head", o.head);
  o.upper_arm = p.get<double>("upper_arm", o.upper_arm);
  o.forearm = p.get<double>("forearm", o.forearm);
  o.shoulder_joint = p.get<int>("shoulder_joint", o.shoulder_joint);
  o.elbow_joint = p.get<int>("elbow_joint", o.elbow_joint);
  if (!(o.upper_arm > 0)) p.fail("upper_arm", "must be > 0 m");
  if (!(o.forearm > 0)) p.fail("forearm", "must be > 0 m");
  if (o.shoulder_joint < 0) p.fail("shoulder_joint", "must be a joint index >= 0");
  if (o.elbow_joint < 0) p.fail("elbow_joint", "must be a joint index >= 0");
  return o;
}

Eigen::Vector3d MockWorld::hand_position() const {
  auto at = [&](int i) { return i < static_cast<int>(arm.size()) ? arm[i] : 0.0; };
  const double a0 = at(options.shoulder_joint);
  const double a1 = a0 + at(options.elbow_joint);
  return options.shoulder + Eigen::Vector3d(options.upper_arm * std::cos(a0) + options.forearm * std::cos(a1),
                                            options.upper_arm * std::sin(a0) + options.forearm * std::sin(a1), 0.0);
}

Eigen::Isometry3d MockWorld::eye_pose(int side) const {
  const double pan = head.size() > 0 ? head[0] : 0.0;
  const double tilt = head.size() > 1 ? head[1] : 0.0;
  const Eigen::Vector3d forward(std::cos(tilt) * std::cos(pan), std::cos(tilt) * std::sin(pan), std::sin(tilt));
  const Eigen::Vector3d right(std::sin(pan), -std::cos(pan), 0.0);
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = right;
  pose.linear().col(1) = down;
  pose.linear().col(2) = forward;
  pose.translation() = options.head + right * (0.5 * options.baseline * side);
  return pose;
}

Status MockTargetPlacer::place(const Eigen::Vector3d& p) {
  if (!p.allFinite()) return {StatusCode::kInvalidArgument, "target position is not finite"};
  world_.target = p;
  ++world_.scene_version;
  return Status::ok();
}

Status MockGroundTruth::link_pose(const std::string& link, Eigen::Isometry3d& world_T_link) const {
  if (link == "hand_led") {
    world_T_link = Eigen::Isometry3d::Identity();
    world_T_link.translation() = world_.hand_position();
  } else if (link == "camera_left_optical_frame") {
    world_T_link = world_.eye_pose(-1);
  } else if (link == "camera_right_optical_frame") {
    world_T_link = world_.eye_pose(+1);
  } else if (link == "camera_optical_frame") {
    world_T_link = world_.eye_pose(0);
  } else {
    return {StatusCode::kInvalidArgument, "mock ground truth knows no link '" + link + "'"};
  }
  return Status::ok();
}

std::vector<std::string> MockGroundTruth::link_names() const {
  return {"hand_led", "camera_left_optical_frame", "camera_right_optical_frame", "camera_optical_frame"};
}

}  // namespace eyehand::rig::mock
