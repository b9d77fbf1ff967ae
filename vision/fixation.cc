#include "vision/fixation.h"
#include "model/core/field_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace eyehand::vision {
namespace {

bool is_sign(double s) { return s == 1.0 || s == -1.0; }

}  // namespace

void FixationConfig::validate() const {
  const FieldCheck require("FixationConfig");
  require(std::isfinite(gain) && gain > 0.0 && gain <= 2.0, "gain", gain, "must be in (0, 2]");
  require(std::isfinite(max_step_rad) && max_step_rad > 0.0, "max_step_rad", max_step_rad,
          "must be positive (rad per tick)");
  require(std::isfinite(tolerance_px) && tolerance_px > 0.0, "tolerance_px", tolerance_px,
          "must be positive (px)");
  require(std::isfinite(tick_s) && tick_s > 0.0, "tick_s", tick_s, "must be positive (s)");
  require(is_sign(pan_sign), "pan_sign", pan_sign, "must be +1 or -1");
  require(is_sign(tilt_sign), "tilt_sign", tilt_sign, "must be +1 or -1");
}

FixationSigns fixation_signs_from_axes(const Eigen::Vector3d& pan_axis, const Eigen::Vector3d& tilt_axis) {
  constexpr double kMinCosine = 0.9;  // ~25 deg
  const double pan_norm = pan_axis.norm();
  const double tilt_norm = tilt_axis.norm();
  if (!(pan_norm > 0.0) || std::abs(pan_axis.z()) < kMinCosine * pan_norm) {
    throw std::invalid_argument("fixation_signs_from_axes: pan axis (" + std::to_string(pan_axis.x()) + ", " +
                                std::to_string(pan_axis.y()) + ", " + std::to_string(pan_axis.z()) +
                                ") is not along +-z (up) of the head frame");
  }
  if (!(tilt_norm > 0.0) || std::abs(tilt_axis.y()) < kMinCosine * tilt_norm) {
    throw std::invalid_argument("fixation_signs_from_axes: tilt axis (" + std::to_string(tilt_axis.x()) + ", " +
                                std::to_string(tilt_axis.y()) + ", " + std::to_string(tilt_axis.z()) +
                                ") is not along +-y (left) of the head frame");
  }
  // +z pan turns the gaze left (the formula's positive); +y tilt turns it down (the
  // formula's negative). See the header.
  return {pan_axis.z() > 0.0 ? 1.0 : -1.0, tilt_axis.y() > 0.0 ? -1.0 : 1.0};
}

FixationController::FixationController(const FixationConfig& config) : config_(config) {
  config_.validate();
}

Eigen::Vector2d FixationController::line_of_sight_correction(const Eigen::Vector3d& p) {
  if (!(p.z() > 0.0)) return Eigen::Vector2d::Zero();
  return {-std::atan(p.x() / p.z()), -std::atan(p.y() / std::hypot(p.x(), p.z()))};
}

double FixationController::error_px(const StereoPoint& target) {
  if (!target.cyclopean_px.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  return target.cyclopean_px.norm();
}

bool FixationController::fixated(const StereoPoint& target) const {
  return target.valid() && error_px(target) <= config_.tolerance_px;
}

FixationCommand FixationController::correction(const StereoPoint& target) const {
  FixationCommand command;
  if (!target.valid() || !target.position_m.allFinite()) {
    command.error_px = std::numeric_limits<double>::quiet_NaN();
    return command;
  }
  const Eigen::Vector2d raw = line_of_sight_correction(target.position_m);
  const double limit = config_.max_step_rad;
  command.valid = true;
  command.d_pan_rad = std::clamp(config_.pan_sign * config_.gain * raw.x(), -limit, limit);
  command.d_tilt_rad = std::clamp(config_.tilt_sign * config_.gain * raw.y(), -limit, limit);
  command.error_px = error_px(target);
  command.fixated = command.error_px <= config_.tolerance_px;
  return command;
}

}  // namespace eyehand::vision
