// The one pinhole camera description: the intrinsics of an image (size, focal lengths,
// principal point) and, for a rectified parallel stereo pair, the baseline. The rig's
// cameras (rig::CameraSpec, rig::StereoSpec), the renderer (render::PinholeCamera adds
// its clip planes) and the vision (vision::StereoGeometry) all speak it, so a camera
// passes from one to the next without a copier and its defaults live here only.
//
// Pixel convention: the centre of the top-left pixel is (0, 0), u right, v down, so the
// image centre is ((width - 1) / 2, (height - 1) / 2). Centre-relative coordinates:
// x = u - cx, y = v - cy.
#pragma once

#include <Eigen/Core>

#include <string_view>

namespace eyehand {

// Largest image side accepted anywhere (px): 16384 keeps a stereo pair's 2 * width and
// width * height * 4 bytes far inside int.
inline constexpr int kMaxImageSide = 16384;
// The experiments' camera: 640 px over a 50 degree horizontal field, square pixels
// (320 / tan 25 deg = 686.2 px); a camera of another width scales it.
inline constexpr double kDefaultFocalPx = 686.2;

struct PinholeIntrinsics {
  int width = 640;   // px
  int height = 480;  // px
  double fx = kDefaultFocalPx;  // focal lengths, px
  double fy = kDefaultFocalPx;
  double cx = 319.5;  // principal point, px (convention above)
  double cy = 239.5;

  // Throws std::invalid_argument "<owner>.<field> = <value>: <rule>" for intrinsics no
  // camera has: a side of 0 or above kMaxImageSide, a focal length that is not positive
  // and finite, a principal point outside the image.
  void validate(std::string_view owner = "camera") const;

  // Square pixels, the given horizontal field of view (rad, in (0, pi)) and the principal
  // point at the image centre. Throws std::invalid_argument naming the bad value.
  static PinholeIntrinsics from_hfov(int width, int height, double hfov_rad);

  Eigen::Matrix3d intrinsic_matrix() const;  // K: [fx 0 cx; 0 fy cy; 0 0 1]
  Eigen::Vector2d to_centered(const Eigen::Vector2d& pixel) const { return {pixel.x() - cx, pixel.y() - cy}; }
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& centered) const { return {centered.x() + cx, centered.y() + cy}; }

  bool operator==(const PinholeIntrinsics&) const = default;
};

// Two rectified, parallel cameras with the same intrinsics (Bumblebee2-like); the right
// eye's optical centre is baseline_m to the +x of the left one's.
struct StereoIntrinsics : PinholeIntrinsics {
  double baseline_m = 0.12;

  const PinholeIntrinsics& eye() const { return *this; }  // either eye's intrinsics
  // PinholeIntrinsics::validate, and a baseline that is positive and finite.
  void validate(std::string_view owner = "stereo camera") const;
  static StereoIntrinsics from_hfov(int width, int height, double hfov_rad, double baseline_m = 0.12);

  bool operator==(const StereoIntrinsics&) const = default;
};

}  // namespace eyehand
