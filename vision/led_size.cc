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

}  // namespace eyehand::vision
