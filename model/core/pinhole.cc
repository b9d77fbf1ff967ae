#include "model/core/pinhole.h"

#include "model/core/field_check.h"

#include <cmath>
#include <numbers>
#include <string>

namespace eyehand {

void PinholeIntrinsics::validate(std::string_view owner) const {
  const FieldCheck require{std::string(owner)};
  require(width > 0 && width <= kMaxImageSide, "width", width, "must be in 1..16384 px");
  require(height > 0 && height <= kMaxImageSide, "height", height, "must be in 1..16384 px");
  require(std::isfinite(fx) && fx > 0, "fx", fx, "must be a positive finite focal length in px");
  require(std::isfinite(fy) && fy > 0, "fy", fy, "must be a positive finite focal length in px");
  // Inside the image: within the outer edges of the edge pixels.
  require(std::isfinite(cx) && cx >= -0.5 && cx <= width - 0.5, "cx", cx, "must be inside the image [-0.5, width - 0.5] px");
  require(std::isfinite(cy) && cy >= -0.5 && cy <= height - 0.5, "cy", cy, "must be inside the image [-0.5, height - 0.5] px");
}

PinholeIntrinsics PinholeIntrinsics::from_hfov(int width, int height, double hfov_rad) {
  const FieldCheck require("camera");
  require(hfov_rad > 0 && hfov_rad < std::numbers::pi, "hfov", hfov_rad, "must be in (0, pi) rad");
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  k.validate();
  return k;
}

Eigen::Matrix3d PinholeIntrinsics::intrinsic_matrix() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

void StereoIntrinsics::validate(std::string_view owner) const {
  PinholeIntrinsics::validate(owner);
  const FieldCheck require{std::string(owner)};
  require(std::isfinite(baseline_m) && baseline_m > 0, "baseline_m", baseline_m, "must be a positive finite baseline in m");
}

StereoIntrinsics StereoIntrinsics::from_hfov(int width, int height, double hfov_rad, double baseline_m) {
  StereoIntrinsics s{PinholeIntrinsics::from_hfov(width, height, hfov_rad), baseline_m};
  s.validate();
  return s;
}

}  // namespace eyehand
