// Where the sim backend's stereo camera sits. Two ways, as labs have them:
//   - the URDF declares the optical frames (eyehand's rig: left_frame/right_frame);
//   - the rig file mounts the pair on a link or on the world (`mount:` + `baseline:`),
//     for a robot whose URDF has no camera, or a camera beside the robot.
#pragma once

#include "model/robot_model.h"
#include "rig/params.h"
#include "rig/stereo_camera.h"
#include "sim/render/camera.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace eyehand::rig::simb {

// One optical frame on a link (or the world, link -1) at a fixed pose: the `mount:` key
//   mount: {link: NAME | world (the simulation's, whatever the URDF calls its root), xyz: [x, y, z], rpy: [r, p, y] | look_at: [x, y, z] [, up: [x, y, z]]}
// (xyz: the optical centre in the link's frame, m; rpy: the optical frame's orientation,
// z forward, x right, y down, URDF convention; look_at: a point in the link's frame on
// the optical axis, with the image's up toward `up`, the link's +z by default), or `mount: auto`: on the
// world where it sees the whole robot at `rest` (world poses of its links), from +x and
// 30 deg above.
struct MountPose {
  int link = -1;
  Eigen::Isometry3d link_T_optical = Eigen::Isometry3d::Identity();
  std::string description;  // "on link L", "on the world", ...
  Eigen::Isometry3d world_T_optical(const std::vector<Eigen::Isometry3d>& link_poses) const;
};
// Reads `mount:` of a camera section. Throws ConfigError naming the key.
MountPose read_mount_pose(const Params& params, const model::RobotModel& model, const std::vector<Eigen::Isometry3d>& rest);

class StereoMount {
 public:
  // Reads from a stereo component's section either left_frame/right_frame (the
  // defaults: eyehand's camera_left/right_optical_frame) or `mount:` (MountPose: its
  // xyz is the point midway between the eyes) with `baseline: B` (m, the right eye at
  // +x of the left; 0.12 by default with mount: auto). Throws ConfigError naming the key.
  static StereoMount read(const std::string& component, const Params& params, const model::RobotModel& model,
                          const std::vector<Eigen::Isometry3d>& rest);

  Eigen::Isometry3d world_T_left(const std::vector<Eigen::Isometry3d>& link_poses) const;
  Eigen::Isometry3d world_T_right(const std::vector<Eigen::Isometry3d>& link_poses) const;
  // Distance between the optical centres (m): the rig file's for a mounted pair, else
  // measured between the URDF's frames.
  double baseline(const std::vector<Eigen::Isometry3d>& link_poses) const;
  // The names a GroundTruth answers for the two optical frames: the URDF links, or
  // "<component>:left" / "<component>:right" for a mounted pair.
  const std::string& left_name() const { return left_name_; }
  const std::string& right_name() const { return right_name_; }
  // "URDF links A, B", "on link L" or "on the world", for messages and `eyehand info`.
  const std::string& description() const { return description_; }

 private:
  int left_link_ = -1, right_link_ = -1;  // carrying links; -1 is the world
  Eigen::Isometry3d link_T_left_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d link_T_right_ = Eigen::Isometry3d::Identity();
  double baseline_ = 0.0;  // m; 0 for URDF frames
  std::string left_name_, right_name_, description_;
};

// Where the sim backend's mono camera sits: `frame: LINK` (a URDF link that is its
// optical frame) or `mount:` (MountPose).
class MonoMount {
 public:
  // Throws ConfigError naming the key.
  static MonoMount read(const std::string& component, const Params& params, const model::RobotModel& model,
                        const std::vector<Eigen::Isometry3d>& rest);
  Eigen::Isometry3d world_T_optical(const std::vector<Eigen::Isometry3d>& link_poses) const {
    return pose_.world_T_optical(link_poses);
  }
  // The name a GroundTruth answers for the optical frame: the URDF link, or
  // "<component>:optical" for a mounted camera.
  const std::string& name() const { return name_; }
  const std::string& description() const { return pose_.description; }

 private:
  MountPose pose_;
  std::string name_;
};

}  // namespace eyehand::rig::simb
