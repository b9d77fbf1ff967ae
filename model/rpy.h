// URDF's orientation convention, for poses written in rig files the way URDF writes them.
#pragma once

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace eyehand::model {

// The rotation of URDF's rpy (roll about x, then pitch about y, then yaw about z, all
// about the fixed axes): Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Matrix3d rpy_rotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The rpy of a rotation, rpy_rotation's inverse: pitch in [-pi/2, pi/2]; at pitch +-pi/2
// (roll and yaw turn about one axis) roll is 0.
inline Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(r(2, 0)) > 1.0 - 1e-12) return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

}  // namespace eyehand::model
