#include "vision/stereo_geometry.h"
#include "model/core/field_check.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace eyehand::vision {
const char* to_string(TriangulationStatus status) {
  switch (status) {
    case TriangulationStatus::kOk: return "ok";
    case TriangulationStatus::kNonPositiveDisparity: return "non-positive disparity";
    case TriangulationStatus::kNonFinite: return "non-finite input";
    case TriangulationStatus::kPartlyHidden: return "partly hidden";
    case TriangulationStatus::kNotAMarker: return "not a marker";
  }
  return "unknown";
}

Eigen::Vector2d cyclopean_position(const StereoGeometry& camera, const Eigen::Vector2d& left_px,
                                   const Eigen::Vector2d& right_px) {
  return 0.5 * (camera.to_centered(left_px) + camera.to_centered(right_px));
}

double vergence_from_depth(double z_m, double baseline_m) {
  if (!(z_m > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * std::atan(baseline_m / (2.0 * z_m));
}

StereoPoint triangulate(const StereoGeometry& camera, const Eigen::Vector2d& left_px,
                        const Eigen::Vector2d& right_px) {
  StereoPoint point;
  if (!left_px.allFinite() || !right_px.allFinite()) {
    point.status = TriangulationStatus::kNonFinite;
    return point;
  }
  const Eigen::Vector2d left = camera.to_centered(left_px);
  const Eigen::Vector2d right = camera.to_centered(right_px);
  point.cyclopean_px = 0.5 * (left + right);
  point.disparity_px = left.x() - right.x();
  if (!(point.disparity_px > 0.0)) {
    point.status = TriangulationStatus::kNonPositiveDisparity;
    return point;
  }
  const double b_over_d = camera.baseline_m / point.disparity_px;
  // fx / fy is exactly 1 for square pixels: the paper's formulas to the last bit.
  point.position_m = {0.5 * (left.x() + right.x()) * b_over_d,
                      0.5 * (left.y() + right.y()) * (camera.fx / camera.fy) * b_over_d, camera.fx * b_over_d};
  point.vergence_rad = vergence_from_depth(point.position_m.z(), camera.baseline_m);
  point.status = TriangulationStatus::kOk;
  return point;
}

}  // namespace eyehand::vision
