// Ground truth that only a simulator knows (simulated backends only): where named
// links and camera frames are in the world, at the current physics instant.
#pragma once

#include "rig/status.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace eyehand::rig {

class GroundTruth {
 public:
  virtual ~GroundTruth() = default;
  // World pose (maps link coordinates to world, m) of a link such as "hand_led" or
  // "camera_left_optical_frame". kInvalidArgument naming the link when unknown.
  virtual Status link_pose(const std::string& link, Eigen::Isometry3d& world_T_link) const = 0;
  // World position (m) of a link's origin.
  Status link_position(const std::string& link, Eigen::Vector3d& world_position) const {
    Eigen::Isometry3d pose;
    Status s = link_pose(link, pose);
    if (s) world_position = pose.translation();
    return s;
  }
  // The names link_pose() accepts.
  virtual std::vector<std::string> link_names() const = 0;
  // Names of the left/right optical frames of the stereo camera.
  virtual std::string left_camera_frame() const { return "camera_left_optical_frame"; }
  virtual std::string right_camera_frame() const { return "camera_right_optical_frame"; }
  // Name of the optical frame of the mono camera `component` (rig/camera.h); "" when
  // there is no such camera.
  virtual std::string camera_frame(const std::string& component) const {
    (void)component;
    return "";
  }
};

}  // namespace eyehand::rig
