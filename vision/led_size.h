// Whether a triangulated LED was seen whole. A sphere of radius R at depth z images as a
// disc of radius f R / z px; a blob much smaller than that in either eye is a partly
// hidden LED, whose centroid is the visible crescent's, biased outward in both eyes, so
// its triangulated depth is off by up to ~20 % (the depth it gives only makes the
// expected disc larger, so the test errs on the side of flagging).
#pragma once

#include "vision/led_detector.h"
#include "vision/stereo_geometry.h"

namespace eyehand::vision {

struct LedSizeCheck {
  double radius_m = 0.0;           // the LED sphere's radius (m); 0 disables the check
  // Smallest accepted ratio of thresholded blob area to the expected disc area. A
  // whole LED measures ~0.8-1.0 of it (the threshold trims the blurred rim).
  double min_area_fraction = 0.6;

  // Throws std::invalid_argument naming the field and value.
  void validate() const;
};

// Area (px^2) of the disc that a sphere of radius_m at depth_m (> 0) images to: an
// ellipse with semi-axes fx r / z and fy r / z.
double expected_led_area_px(double fx, double fy, double radius_m, double depth_m);

// The blob area over the expected area in the eye where it is smallest; NaN unless the
// point is valid and the check enabled.
double visible_area_fraction(const StereoGeometry& camera, const StereoPoint& point, const StereoLedObservation& seen,
                             const LedSizeCheck& check);

// When `point` is valid and its LED partly hidden by `check`, marks it
// TriangulationStatus::kPartlyHidden with no position (not a wrong one). Returns
// whether it did.
bool flag_partly_hidden(const StereoGeometry& camera, const LedSizeCheck& check, const StereoLedObservation& seen,
                        StereoPoint& point);

}  // namespace eyehand::vision
