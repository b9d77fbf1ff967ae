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
  // A blob larger than this many times the expected disc in either eye, or whose bounding
  // box is narrower than min_roundness of its length, is no LED at all: a lit coloured
  // part of the robot (a red arm cover) or two things merged. Generous, so that a whole
  // LED with blur and pixelisation always passes.
  double max_area_fraction = 4.0;
  double min_roundness = 0.3;
  // The detector's blur spreads a small LED's blob by its kernel's radius (px) all round:
  // the upper bound is of the disc grown by it, so that an LED of 1 px radius passes.
  double blur_margin_px = 2.0;
  // Roundness is judged only for blobs of at least this many pixels: smaller ones are
  // too coarsely pixelised to have a shape.
  double min_area_for_shape_px = 12.0;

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

// When `point` is valid and a blob is no LED by `check` (too large at its depth, or not
// round), marks it TriangulationStatus::kNotAMarker with no position. Returns whether it
// did. A disabled check (radius 0) judges nothing.
bool flag_not_a_marker(const StereoGeometry& camera, const LedSizeCheck& check, const StereoLedObservation& seen,
                       StereoPoint& point);

}  // namespace eyehand::vision
