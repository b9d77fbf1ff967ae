// Parallel stereo geometry (Bumblebee2-like): image-centre-relative positions, the
// paper's triangulation in the cyclopean camera frame, and the derived vergence.
//
// Pixel convention: the centre of the top-left pixel is (0, 0), u right, v down.
// Centre-relative coordinates: x = u - cx, y = v - cy. Cyclopean camera frame: origin
// midway between the two optical centres, x right, y down, z forward (metres).
#pragma once

#include "model/core/pinhole.h"

#include <Eigen/Core>

#include <limits>

namespace eyehand::vision {

// Intrinsics shared by both (rectified, parallel) cameras and their baseline: the one
// pinhole stereo type (model/core/pinhole.h), the rig's StereoSpec too, so the camera a
// rig reports is the geometry vision computes with.
using StereoGeometry = StereoIntrinsics;

enum class TriangulationStatus {
  kOk,
  kNonPositiveDisparity,  // d = x_left - x_right <= 0: at or beyond infinity, or mismatched
  kNonFinite,             // a NaN or infinite input
  kPartlyHidden,          // seen, but smaller than a whole LED at its depth (led_size.h)
  kNotAMarker,            // seen, but far larger than the LED at its depth, or not round (led_size.h)
};

const char* to_string(TriangulationStatus status);

// One stereo measurement. Only `cyclopean_px` and `disparity_px` are meaningful when
// the status is not kOk; position and vergence are then NaN.
struct StereoPoint {
  TriangulationStatus status = TriangulationStatus::kNonFinite;
  Eigen::Vector3d position_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double disparity_px = 0.0;                          // x_left - x_right (px)
  double vergence_rad = std::numeric_limits<double>::quiet_NaN();  // 2 atan(B / (2 Zc))
  Eigen::Vector2d cyclopean_px = Eigen::Vector2d::Zero();  // mean centre-relative position (px)
  bool valid() const { return status == TriangulationStatus::kOk; }
};

// Triangulates from the two pixel positions (u, v) of the same point with the paper's
// formulas: Zc = fx B / d, Xc = (xl + xr) B / (2 d), Yc = (fx / fy) (yl + yr) B / (2 d)
// (the paper's camera has fx = fy; Y = y Zc / fy on any other). Never
// divides by a non-positive disparity: that is reported in the status. Does not throw
// (call camera.validate() once when the camera is configured).
StereoPoint triangulate(const StereoGeometry& camera, const Eigen::Vector2d& left_px,
                        const Eigen::Vector2d& right_px);

// Mean of the two centre-relative image positions (px): zero when the point is on the
// cyclopean axis, which is what fixation drives to zero.
Eigen::Vector2d cyclopean_position(const StereoGeometry& camera, const Eigen::Vector2d& left_px,
                                   const Eigen::Vector2d& right_px);

// Angle between the two lines of sight at a point at depth z_m on the cyclopean axis:
// 2 atan(B / (2 z)) (rad). NaN unless z_m > 0.
double vergence_from_depth(double z_m, double baseline_m);

}  // namespace eyehand::vision
