// URDF's orientation convention, for poses written in rig files the way URDF writes them.
#pragma once

#include <Eigen/Geometry>

namespace eyehand::model {

// The rotation of URDF's rpy (roll about x, then pitch about y, then yaw about z, all
// about the fixed axes): Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Matrix3d rpy_rotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace eyehand::model
