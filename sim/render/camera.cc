#include "sim/render/camera.h"

#include "model/core/field_check.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace eyehand::render {

void PinholeCamera::validate() const {
  PinholeIntrinsics::validate("PinholeCamera");
  const FieldCheck require("PinholeCamera");
  require(std::isfinite(near_m) && near_m > 0, "near_m", near_m, "must be positive (m)");
  require(std::isfinite(far_m) && far_m > near_m, "far_m", far_m,
          "must be finite and greater than near_m = " + std::to_string(near_m));
}

std::optional<Eigen::Vector2d> project(const PinholeCamera& camera,
                                       const Eigen::Isometry3d& world_T_optical,
                                       const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = world_T_optical.inverse() * p_world;
  if (p.z() <= 0) return std::nullopt;
  return Eigen::Vector2d(camera.fx * p.x() / p.z() + camera.cx,
                         camera.fy * p.y() / p.z() + camera.cy);
}

std::optional<Eigen::AlignedBox2d> sphere_image_bounds(const PinholeCamera& camera,
                                                       const Eigen::Vector3d& c, double radius) {
  if (c.z() + radius < camera.near_m || c.z() - radius > camera.far_m) return std::nullopt;
  const double inf = std::numeric_limits<double>::infinity();
  if (c.z() <= radius) return Eigen::AlignedBox2d(Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(inf, inf));
  // In the plane of each image axis and the optical axis the sphere is a disc wholly at
  // Z > 0; X / Z over the disc spans the tangents' angles, centre angle +- asin(r / d).
  Eigen::Vector2d lo, hi;
  const double f[2] = {camera.fx, camera.fy}, principal[2] = {camera.cx, camera.cy};
  for (int a = 0; a < 2; ++a) {
    const double centre_angle = std::atan2(c[a], c.z());
    const double half_angle = std::asin(radius / std::hypot(c[a], c.z()));
    lo[a] = f[a] * std::tan(centre_angle - half_angle) + principal[a];
    hi[a] = f[a] * std::tan(centre_angle + half_angle) + principal[a];
  }
  return Eigen::AlignedBox2d(lo, hi);
}

Eigen::Isometry3d optical_look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d axis = target - eye;
  const Eigen::Vector3d right = axis.cross(up);
  if (!(axis.norm() > 1e-9) || !(right.norm() > 1e-9 * axis.norm() * up.norm())) {
    throw std::invalid_argument(up == Eigen::Vector3d::UnitZ()
                                    ? "look-at target is at the eye or straight above or below it: no image up direction (give up:)"
                                    : "look-at target is at the eye, or up is along the line of sight: no image up direction");
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(2) = axis.normalized();           // z forward
  t.linear().col(0) = right.normalized();          // x right
  t.linear().col(1) = t.linear().col(2).cross(t.linear().col(0));  // y down
  t.translation() = eye;
  return t;
}

Eigen::Matrix4d gl_projection(const PinholeCamera& c) {
  // x_ndc = 2 (u + 0.5) / W - 1 with u = fx X/Z + cx, and the same for y with v; so
  // clip = (2 fx/W X + (2 (cx + 0.5)/W - 1) Z, ..., A Z + B, Z).
  const double w = c.width, h = c.height, n = c.near_m, f = c.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * c.fx / w;
  p(0, 2) = 2.0 * (c.cx + 0.5) / w - 1.0;
  p(1, 1) = 2.0 * c.fy / h;
  p(1, 2) = 2.0 * (c.cy + 0.5) / h - 1.0;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p;
}

double linearize_depth(const PinholeCamera& c, double d) {
  if (d >= 1.0) return std::numeric_limits<double>::infinity();
  const double n = c.near_m, f = c.far_m;
  const double z_ndc = 2.0 * d - 1.0;
  return 2.0 * f * n / ((f + n) - z_ndc * (f - n));
}

}  // namespace eyehand::render
