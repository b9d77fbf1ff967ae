// The image of a sphere under a pinhole camera, computed analytically, and the
// centroid of a thresholded red blob: the independent side of the LED-centroid tests.
#pragma once

#include "sim/render/camera.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <optional>

namespace eyehand::render::testing {

// Centre of the ellipse that a sphere (centre, radius r) projects to. The rays tangent
// to the sphere form the cone d^T (C C^T - (|C|^2 - r^2) I) d = 0 (C: centre in the
// optical frame); with d = K^-1 [u v 1]^T it is the conic x^T Q x = 0, Q = K^-T M K^-1,
// whose centre solves Q(0:1,0:1) c = -Q(0:1,2). Off the optical axis this is not the
// projection of the sphere's centre (it lies farther out), which is why the test uses it.
inline Eigen::Vector2d sphere_image_centre(const PinholeCamera& cam, const Eigen::Isometry3d& world_T_optical,
                                           const Eigen::Vector3d& centre_world, double r) {
  const Eigen::Vector3d c = world_T_optical.inverse() * centre_world;
  const Eigen::Matrix3d m = c * c.transpose() - (c.squaredNorm() - r * r) * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d k_inv = cam.intrinsic_matrix().inverse();
  const Eigen::Matrix3d q = k_inv.transpose() * m * k_inv;
  return q.topLeftCorner<2, 2>().ldlt().solve(-q.topRightCorner<2, 1>());
}

struct Blob {
  Eigen::Vector2d centroid;  // mean of the pixel centres in the mask (pixels)
  int pixels = 0;
  bool touches_border = false;
};

// Pixels that read as the red LED (BGR image): R high, G and B low.
inline bool is_led_red(const cv::Vec3b& bgr) { return bgr[2] >= 200 && bgr[1] <= 80 && bgr[0] <= 80; }

inline std::optional<Blob> red_blob(const cv::Mat& bgr) {
  Blob b;
  double su = 0, sv = 0;
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u) {
      if (!is_led_red(bgr.at<cv::Vec3b>(v, u))) continue;
      su += u;
      sv += v;
      ++b.pixels;
      if (u == 0 || v == 0 || u == bgr.cols - 1 || v == bgr.rows - 1) b.touches_border = true;
    }
  }
  if (b.pixels == 0) return std::nullopt;
  b.centroid = Eigen::Vector2d(su / b.pixels, sv / b.pixels);
  return b;
}

}  // namespace eyehand::render::testing
