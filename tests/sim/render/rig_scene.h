// The real rig (assets/urdf/eyehand_rig.urdf) with its kinematics, for the renderer's
// rig tests and benchmark: link poses for a joint vector and a head aimed at a point.
#pragma once

#include "model/kinematics.h"
#include "model/robot_model.h"

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

namespace eyehand::render::testing {

inline std::filesystem::path rig_urdf_path() {
  return std::filesystem::path(EYEHAND_ASSETS_DIR) / "urdf" / "eyehand_rig.urdf";
}

struct RigScene {
  std::shared_ptr<const model::RobotModel> robot;
  const model::RobotModel& model;  // *robot
  std::unique_ptr<model::Kinematics> kinematics;
  int pan_q = -1, tilt_q = -1;                  // indices into q
  int led_link = -1, left_link = -1, right_link = -1, cyclops_link = -1;

  explicit RigScene(const std::filesystem::path& urdf)
      : robot(std::make_shared<const model::RobotModel>(model::load_urdf(urdf))), model(*robot) {
    kinematics = std::make_unique<model::Kinematics>(robot);
    pan_q = kinematics->q_index(model.joint_index("head_pan_joint"));
    tilt_q = kinematics->q_index(model.joint_index("head_tilt_joint"));
    led_link = model.link_index("hand_led");
    left_link = model.link_index("camera_left_optical_frame");
    right_link = model.link_index("camera_right_optical_frame");
    cyclops_link = model.link_index("camera_optical_frame");
  }
  RigScene(const RigScene&) = delete;
  RigScene& operator=(const RigScene&) = delete;

  Eigen::Vector3d led_position(const Eigen::VectorXd& q) const {
    return kinematics->link_pose(q, led_link).translation();
  }

  // Turns pan and tilt in q so that the cyclopean optical axis passes through
  // target_world (geometric fixation from ground truth): the pan/tilt corrections of
  // SPEC section 2, iterated because the pan axis is offset from the cameras.
  void aim_head(Eigen::VectorXd& q, const Eigen::Vector3d& target_world) const {
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d p = kinematics->link_pose(q, cyclops_link).inverse() * target_world;
      const double d_pan = -std::atan2(p.x(), p.z());
      const double d_tilt = -std::atan2(p.y(), std::hypot(p.x(), p.z()));
      q[pan_q] += d_pan;
      q[tilt_q] += d_tilt;
      if (std::abs(d_pan) + std::abs(d_tilt) < 1e-10) break;
    }
    q = kinematics->clamp(q);
  }
};

}  // namespace eyehand::render::testing
