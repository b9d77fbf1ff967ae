// Pinhole camera model shared by the renderer, the tests and anything that needs to
// know where a world point lands in an image.
//
// Pixel convention: the centre of the top-left pixel is (0, 0), u to the right, v down,
// so the image centre is ((width - 1) / 2, (height - 1) / 2). Camera poses are
// world_T_optical with the optical-frame convention: z forward, x right, y down.
#pragma once

#include "model/core/pinhole.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>

namespace eyehand::render {

// The one pinhole type (model/core/pinhole.h) with the clip planes a renderer needs.
struct PinholeCamera : PinholeIntrinsics {
  double near_m = 0.05;  // clip planes along the optical axis (m)
  double far_m = 10.0;

  PinholeCamera() = default;
  explicit PinholeCamera(const PinholeIntrinsics& intrinsics, double near = 0.05, double far = 10.0)
      : PinholeIntrinsics(intrinsics), near_m(near), far_m(far) {}

  // Throws std::invalid_argument naming the field and its value: the intrinsics'
  // rules (PinholeIntrinsics::validate), and not 0 < near_m < far_m.
  void validate() const;

  // A camera with square pixels, the given horizontal field of view (radians, in
  // (0, pi)) and the principal point at the image centre. Throws std::invalid_argument.
  static PinholeCamera from_hfov(int width, int height, double hfov_rad) {
    return PinholeCamera(PinholeIntrinsics::from_hfov(width, height, hfov_rad));
  }
};

// Where world point `p_world` lands: u = fx X/Z + cx, v = fy Y/Z + cy, with (X, Y, Z)
// the point in the optical frame. std::nullopt when Z <= 0 (behind the camera).
// The result may be outside the image. Pure maths, no OpenGL.
std::optional<Eigen::Vector2d> project(const PinholeCamera& camera,
                                       const Eigen::Isometry3d& world_T_optical,
                                       const Eigen::Vector3d& p_world);

// What a sphere can cover in the image: the pixel-coordinate box (u, v, same convention
// as project()) that holds the projection of every point of the sphere of `radius` (m)
// centred at `center_optical` (optical frame), from the tangents to the sphere through
// the camera centre. std::nullopt when the sphere is wholly nearer than near_m or
// farther than far_m (clipped away: it covers nothing). The whole plane (infinite box)
// when the sphere reaches the plane Z = 0, where the projection is unbounded.
std::optional<Eigen::AlignedBox2d> sphere_image_bounds(const PinholeCamera& camera,
                                                       const Eigen::Vector3d& center_optical, double radius);

// world_T_optical of a camera at `eye` (world, m) whose optical axis passes through
// `target`, with the image's up toward `up` (world +z by default; any vector not along
// the axis: the image's up is its part across the axis). Throws std::invalid_argument
// when target is at eye or `up` is along the line of sight (no up direction).
Eigen::Isometry3d optical_look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                  const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

// OpenGL projection matrix for points in the optical frame (clip w = Z), such that
// rasterising into a framebuffer of camera.width x camera.height agrees with
// project(): window x = u + 0.5 and window y = v + 0.5, i.e. framebuffer row j is image
// row v = j and glReadPixels returns the top image row first. This mirrors the image,
// so front faces wind clockwise in window space. Depth maps near_m..far_m to -1..1.
Eigen::Matrix4d gl_projection(const PinholeCamera& camera);

// Metres along the optical axis from a [0, 1] depth-buffer value written with
// gl_projection(camera); +infinity for 1 (nothing drawn).
double linearize_depth(const PinholeCamera& camera, double depth_buffer_value);

}  // namespace eyehand::render
