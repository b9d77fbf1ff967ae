#include "vision/led_size.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace eyehand::vision {

void LedSizeCheck::validate() const {
  if (!(radius_m >= 0.0 && std::isfinite(radius_m))) {
    throw std::invalid_argument("led size check: radius_m = " + std::to_string(radius_m) + " must be >= 0 m");
  }
  if (!(min_area_fraction > 0.0 && min_area_fraction <= 1.0)) {
    throw std::invalid_argument("led size check: min_area_fraction = " + std::to_string(min_area_fraction) +
                                " must be in (0, 1]");
  }
  if (!(max_area_fraction > 1.0) || !std::isfinite(max_area_fraction))
    throw std::invalid_argument("led size check: max_area_fraction = " + std::to_string(max_area_fraction) + " must be > 1");
  if (!(min_roundness >= 0.0 && min_roundness <= 1.0))
    throw std::invalid_argument("led size check: min_roundness = " + std::to_string(min_roundness) + " must be in [0, 1]");
  if (!(blur_margin_px >= 0.0) || !std::isfinite(blur_margin_px))
    throw std::invalid_argument("led size check: blur_margin_px = " + std::to_string(blur_margin_px) + " must be >= 0");
  if (!(min_area_for_shape_px >= 0.0) || !std::isfinite(min_area_for_shape_px))
    throw std::invalid_argument("led size check: min_area_for_shape_px = " + std::to_string(min_area_for_shape_px) +
                                " must be >= 0");
}

double expected_led_area_px(double fx, double fy, double radius_m, double depth_m) {
  return M_PI * (fx * radius_m / depth_m) * (fy * radius_m / depth_m);
}

double visible_area_fraction(const StereoGeometry& camera, const StereoPoint& point, const StereoLedObservation& seen,
                             const LedSizeCheck& check) {
  if (!point.valid() || !(check.radius_m > 0.0) || !seen.seen_by_both()) return std::numeric_limits<double>::quiet_NaN();
  const double expected = expected_led_area_px(camera.fx, camera.fy, check.radius_m, point.position_m.z());
  return std::min(seen.left.area_px, seen.right.area_px) / expected;
}

bool flag_partly_hidden(const StereoGeometry& camera, const LedSizeCheck& check, const StereoLedObservation& seen,
                        StereoPoint& point) {
  const double fraction = visible_area_fraction(camera, point, seen, check);
  if (!(fraction < check.min_area_fraction)) return false;  // NaN: nothing to judge
  point.status = TriangulationStatus::kPartlyHidden;
  point.position_m.setConstant(std::numeric_limits<double>::quiet_NaN());
  point.vergence_rad = std::numeric_limits<double>::quiet_NaN();
  return true;
}

bool flag_not_a_marker(const StereoGeometry& camera, const LedSizeCheck& check, const StereoLedObservation& seen,
                       StereoPoint& point) {
  if (!point.valid() || !(check.radius_m > 0.0) || !seen.seen_by_both()) return false;
  const double z = point.position_m.z();
  const double grown = M_PI * (camera.fx * check.radius_m / z + check.blur_margin_px) *
                       (camera.fy * check.radius_m / z + check.blur_margin_px);
  bool plausible = std::max(seen.left.area_px, seen.right.area_px) <= check.max_area_fraction * grown;
  for (const LedObservation* o : {&seen.left, &seen.right}) {
    if (o->area_px < check.min_area_for_shape_px || o->box.empty()) continue;
    const double w = o->box.width, h = o->box.height;
    plausible = plausible && std::min(w, h) >= check.min_roundness * std::max(w, h);
  }
  if (plausible) return false;
  point.status = TriangulationStatus::kNotAMarker;
  point.position_m.setConstant(std::numeric_limits<double>::quiet_NaN());
  point.vergence_rad = std::numeric_limits<double>::quiet_NaN();
  return true;
}

}  // namespace eyehand::vision
