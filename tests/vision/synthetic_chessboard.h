// Chessboard views through a lens model written out here, independently of OpenCV's
// calibration code: each pixel's ray is found by inverting the model's radial mapping
// (a table of the forward mapping, searched), then met with the board's plane. The
// models are the equidistant fisheye (r_d = theta (1 + k1 theta^2 + ... + k4 theta^8),
// theta the angle off the axis) and the rational polynomial (r_d = r (1 + k1 r^2 + k2 r^4
// + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6), r = tan theta), radial only.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace eyehand::testing {

struct SyntheticLens {
  int width = 320, height = 240;
  double fx = 150, fy = 148, cx = 161.5, cy = 118.0;
  bool fisheye = true;
  std::array<double, 6> k{};  // fisheye: k1..k4; rational: k1 k2 k3 (numerator) k4 k5 k6 (denominator)

  // Distorted normalised radius of a ray theta off the axis.
  double distorted(double theta) const {
    if (fisheye) {
      const double t2 = theta * theta;
      return theta * (1 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
    }
    const double r = std::tan(theta), r2 = r * r;
    return r * (1 + r2 * (k[0] + r2 * (k[1] + r2 * k[2]))) / (1 + r2 * (k[3] + r2 * (k[4] + r2 * k[5])));
  }
};

struct BoardPose {
  cv::Matx33d R;  // board axes in the left camera's frame
  cv::Vec3d t;    // the board's first inner corner in the left camera's frame, m
};

// Each pixel's rays through the lens, 3x3 per pixel (supersampled), as (x, y) on the
// plane z = 1 of the camera's frame; NaN where no ray of the model's range lands.
struct LensRays {
  static constexpr int kSub = 3;
  int width = 0, height = 0;
  std::vector<cv::Vec2d> rays;  // (v * width + u) * kSub * kSub + sub
};

inline LensRays lens_rays(const SyntheticLens& lens) {
  // theta(r_d) from a table of the forward mapping, which is increasing up to theta_max.
  constexpr int kTable = 20000;
  const double theta_max = lens.fisheye ? 1.45 : 1.2;
  std::vector<double> rd(kTable + 1);
  for (int i = 0; i <= kTable; ++i) rd[i] = lens.distorted(theta_max * i / kTable);
  LensRays out;
  out.width = lens.width;
  out.height = lens.height;
  constexpr int kSub = LensRays::kSub;
  out.rays.reserve(static_cast<std::size_t>(lens.width) * lens.height * kSub * kSub);
  for (int v = 0; v < lens.height; ++v) {
    for (int u = 0; u < lens.width; ++u) {
      for (int sv = 0; sv < kSub; ++sv) {
        for (int su = 0; su < kSub; ++su) {
          const double x = (u + (su + 0.5) / kSub - 0.5 - lens.cx) / lens.fx;
          const double y = (v + (sv + 0.5) / kSub - 0.5 - lens.cy) / lens.fy;
          const double r = std::hypot(x, y);
          const auto it = std::upper_bound(rd.begin(), rd.end(), r);
          if (it == rd.end()) {
            out.rays.emplace_back(NAN, NAN);
            continue;
          }
          const auto i = static_cast<int>(it - rd.begin());  // rd[i-1] <= r < rd[i]
          const double theta = i == 0 ? 0 : theta_max * (i - 1 + (r - rd[i - 1]) / (rd[i] - rd[i - 1])) / kTable;
          const double s = r > 0 ? std::tan(theta) / r : 1;
          out.rays.emplace_back(x * s, y * s);
        }
      }
    }
  }
  return out;
}

// A view of a board of `inner` corners and `square` m squares (a white margin of one
// square around it) from the left eye (x right, y down, z forward), or from the right
// eye, `eye_x` m along +x and parallel to it. 8-bit grey.
inline cv::Mat render_chessboard(const LensRays& rays, const BoardPose& pose, cv::Size inner, double square,
                                 double eye_x = 0) {
  const cv::Vec3d n(pose.R(0, 2), pose.R(1, 2), pose.R(2, 2));
  const cv::Vec3d origin = pose.t - cv::Vec3d(eye_x, 0, 0);  // the board in this eye's frame
  const double d = n.dot(origin);
  constexpr int kSub = LensRays::kSub;
  cv::Mat img(rays.height, rays.width, CV_8UC1);
  const cv::Vec2d* ray = rays.rays.data();
  for (int v = 0; v < rays.height; ++v) {
    for (int u = 0; u < rays.width; ++u) {
      double sum = 0;
      for (int k = 0; k < kSub * kSub; ++k, ++ray) {
        double level = 120;  // background
        const double along = n[0] * (*ray)[0] + n[1] * (*ray)[1] + n[2];
        if (!std::isnan((*ray)[0]) && along * d > 0) {
          const double lambda = d / along;
          const cv::Vec3d p(lambda * (*ray)[0] - origin[0], lambda * (*ray)[1] - origin[1], lambda - origin[2]);
          const double bx = pose.R(0, 0) * p[0] + pose.R(1, 0) * p[1] + pose.R(2, 0) * p[2];
          const double by = pose.R(0, 1) * p[0] + pose.R(1, 1) * p[1] + pose.R(2, 1) * p[2];
          const int ix = static_cast<int>(std::floor(bx / square)) + 1, iy = static_cast<int>(std::floor(by / square)) + 1;
          if (ix >= -1 && ix <= inner.width + 1 && iy >= -1 && iy <= inner.height + 1) {
            const bool in_squares = ix >= 0 && ix <= inner.width && iy >= 0 && iy <= inner.height;
            level = in_squares && (ix + iy) % 2 == 0 ? 25 : 230;
          }
        }
        sum += level;
      }
      img.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(sum / (kSub * kSub));
    }
  }
  return img;
}

// `count` poses that keep a 9x6 board of 3 cm squares in view of both eyes at `depth` m:
// spread over the image, tilted up to about 25 degrees.
inline std::vector<BoardPose> board_poses(int count, double depth, double spread) {
  std::vector<BoardPose> poses;
  for (int i = 0; i < count; ++i) {
    const double a = 0.45 * std::sin(1.7 * i), b = 0.4 * std::cos(2.3 * i + 0.5), c = 0.15 * std::sin(0.9 * i);
    const cv::Matx33d rx(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a));
    const cv::Matx33d ry(std::cos(b), 0, std::sin(b), 0, 1, 0, -std::sin(b), 0, std::cos(b));
    const cv::Matx33d rz(std::cos(c), -std::sin(c), 0, std::sin(c), std::cos(c), 0, 0, 0, 1);
    const cv::Matx33d R = rx * ry * rz;
    const cv::Vec3d centre(spread * std::sin(2.1 * i + 0.3), 0.7 * spread * std::cos(1.3 * i), depth * (1 + 0.15 * std::sin(i)));
    const cv::Vec3d half(4 * 0.03, 2.5 * 0.03, 0);  // from the first inner corner to the board's centre
    poses.push_back({R, centre - R * half});
  }
  return poses;
}

}  // namespace eyehand::testing
