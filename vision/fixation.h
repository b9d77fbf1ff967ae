// Binocular fixation for the pan-tilt head (paper section III, SPEC section 2): from the
// triangulated target, the pan and tilt corrections that bring it onto the cyclopean
// axis. Pure maths; the caller adds the corrections to the head's angles every tick.
//
// Sign conventions (derived here, set in FixationConfig):
// The formulas give corrections of the line of sight in the cyclopean optical frame
// (x right, y down, z forward):
//   d_pan  = -atan(Xc / Zc)                    negative when the target is to the right
//   d_tilt = -atan(Yc / sqrt(Xc^2 + Zc^2))     negative when the target is below
// A target to the right (Xc > 0) needs the line of sight to turn right, and one below
// (Yc > 0) needs it to turn down. So the formulas' sign means "turn left is positive"
// and "turn up is positive". The joint commands are
//   pan  += pan_sign  * gain * d_pan     (saturated to max_step_rad)
//   tilt += tilt_sign * gain * d_tilt
// In the head frame at rest (x forward, y left, z up):
// - pan about +z (z up, right-hand rule): a positive angle turns the line of sight LEFT,
//   as the formula's positive d_pan does, so pan_sign = +1 (the default). Pan about -z:
//   pan_sign = -1.
// - tilt about -y (the axis pointing right): a positive angle turns forward (x) towards
//   +z, i.e. UP, as the formula's positive d_tilt does, so tilt_sign = +1. This is the
//   shipped rig (assets/urdf/eyehand_rig.urdf: pan axis "0 0 1", tilt axis "0 -1 0"), so
//   the defaults apply the paper's formulas unchanged. Tilt about +y (the common
//   "0 1 0" URDF axis): a positive angle turns the line of sight DOWN, tilt_sign = -1.
// fixation_signs_from_axes() applies exactly this rule to a rig's joint axes.
#pragma once

#include "vision/stereo_geometry.h"

#include <Eigen/Core>

namespace eyehand::vision {

struct FixationConfig {
  double gain = 1.0;           // fraction of the computed correction applied per tick (0, 2]
  double max_step_rad = 0.2;   // saturation of each of |pan step|, |tilt step| per tick (rad)
  double tolerance_px = 2.0;   // fixated when the cyclopean image error is at most this (px)
  double tick_s = 0.040;       // control period (s), 25 Hz as in the paper
  double pan_sign = +1.0;      // +1: positive pan turns the line of sight left (axis +z up)
  double tilt_sign = +1.0;     // +1: positive tilt turns the line of sight up (axis -y, right)

  // Throws std::invalid_argument naming the field: gain outside (0, 2], non-positive
  // max_step_rad, tolerance_px or tick_s, or a sign other than +1 / -1.
  void validate() const;
};

struct FixationSigns {
  double pan_sign = +1.0;
  double tilt_sign = +1.0;
};

// Signs for the rig's pan and tilt joint axes, each expressed in the head frame at rest
// (x forward, y left, z up; need not be unit). Throws std::invalid_argument unless the
// pan axis is within ~25 deg of +-z and the tilt axis within ~25 deg of +-y.
FixationSigns fixation_signs_from_axes(const Eigen::Vector3d& pan_axis,
                                       const Eigen::Vector3d& tilt_axis);

struct FixationCommand {
  bool valid = false;     // false: no usable measurement; the steps are then zero
  double d_pan_rad = 0.0;   // add to the pan joint angle (rad), already signed and saturated
  double d_tilt_rad = 0.0;  // add to the tilt joint angle (rad)
  double error_px = 0.0;    // cyclopean image error (px), NaN when not valid
  bool fixated = false;     // error_px <= tolerance_px
};

class FixationController {
 public:
  // Throws std::invalid_argument (from config.validate()).
  explicit FixationController(const FixationConfig& config = {});

  // Corrections for a triangulated target. An invalid point (see StereoPoint) gives an
  // invalid command with zero steps: hold the head. Does not throw.
  FixationCommand correction(const StereoPoint& target) const;

  // Raw (unsigned, unsaturated, gain 1) angles of the paper's formulas for a point in
  // the cyclopean optical frame (m). Requires z > 0 (else returns zeros).
  static Eigen::Vector2d line_of_sight_correction(const Eigen::Vector3d& point_m);

  // Cyclopean image error (px): the norm of the mean centre-relative position.
  static double error_px(const StereoPoint& target);
  bool fixated(const StereoPoint& target) const;

  const FixationConfig& config() const { return config_; }

 private:
  FixationConfig config_;
};

}  // namespace eyehand::vision
