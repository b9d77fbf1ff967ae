// A stereo camera's calibration as labs keep it, read into rectification maps and the
// rectified pinhole the rig publishes (StereoSpec). Two formats:
//
// - OpenCV FileStorage (YAML or XML), as cv::stereoCalibrate / cv::stereoRectify and
//   OpenCV's stereo_calib sample write it: M1 D1 M2 D2 (intrinsics, distortion),
//   R T (the right camera from the left), R1 R2 P1 P2 (rectification); Q is optional.
//   The image size is the file's image_width / image_height (or imageSize) when given,
//   else the component's width / height. `distortion_model` (optional, as eyehand
//   calibrate writes it): plumb_bob or rational_polynomial (OpenCV's polynomial model,
//   the default) or fisheye (cv::fisheye, four coefficients).
// - A pair of ROS camera_info YAML files (left, right): image_width, image_height,
//   camera_matrix, distortion_model, distortion_coefficients, rectification_matrix,
//   projection_matrix, each matrix {rows, cols, data}; the right camera's P[0][3] = -fx' B;
//   ROS calls the fisheye model equidistant.
//
// The rectified spec is P1's focal lengths and principal point, and B = -P2[0][3] / P2[0][0].
// What a file says is checked before it is used, since a wrong number here gives
// rectified frames that look plausible and are not: focal lengths positive, the
// principal points inside the image, R R1 R2 rotations (orthonormal, determinant +1)
// with R2 R = R1 (both eyes rectified to one orientation), P1 and P2 one rectified
// pinhole (the same fx, fy, cx, cy; the left at the origin; a horizontal pair) whose
// baseline is positive and, in the OpenCV format, equals |T|.
#pragma once

#include "rig/camera.h"
#include "rig/stereo_camera.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>

namespace eyehand::rig::camera {

// How the raw images are distorted: OpenCV's polynomial model (k1 k2 p1 p2 [k3 [k4 k5
// k6 [s1..s4 [tx ty]]]]: plumb_bob, rational_polynomial, ...) or its fisheye model
// (cv::fisheye, k1..k4 of the equidistant projection).
enum class DistortionModel { kPolynomial, kFisheye };
const char* distortion_model_name(DistortionModel model);  // "polynomial", "fisheye"

struct StereoCalibration {
  cv::Size image_size;           // per eye, px
  DistortionModel model = DistortionModel::kPolynomial;
  cv::Mat K1, D1, K2, D2;        // raw intrinsics (3x3) and distortion (1xN), CV_64F
  cv::Mat R1, R2, P1, P2;        // rectification (3x3) and rectified projection (3x4)
  StereoSpec rectified() const;  // the pinhole of the rectified pair
};

// Deepest nesting a calibration file may have (its matrices nest three levels): the
// text is measured before OpenCV's or yaml-cpp's parser sees it.
inline constexpr int kMaxCalibrationNesting = 64;

// Throws std::runtime_error "FILE: KEY: problem": unreadable file, not a regular file,
// larger than model::InputKind::kCalibration's limit, nested deeper than
// kMaxCalibrationNesting, a compressed (.gz) file, missing key, a matrix of the wrong size
// or with a non-finite entry, any of the checks above that fails, image sizes that differ
// between the two files.
StereoCalibration read_opencv_stereo_calibration(const std::filesystem::path& file, cv::Size fallback_size);
StereoCalibration read_ros_camera_info_pair(const std::filesystem::path& left, const std::filesystem::path& right);

// One camera's calibration (a mono camera): its raw intrinsics and distortion, and the
// pinhole its images are undistorted to (a ROS camera_info's projection matrix, or the
// raw intrinsics themselves).
struct MonoCalibration {
  cv::Size image_size;
  DistortionModel model = DistortionModel::kPolynomial;
  cv::Mat K, D, R, P;  // R: 3x3 rectification (identity without one), P: 3x4
  CameraSpec undistorted() const;
};
// A ROS camera_info file, or an OpenCV FileStorage file with camera_matrix and
// distortion_coefficients (as OpenCV's calibration sample writes), image_width and
// image_height. Throws std::runtime_error "FILE: KEY: problem" as above.
MonoCalibration read_mono_calibration(const std::filesystem::path& file);

// The per-eye maps for cv::remap (CV_16SC2 + CV_16UC1, built once).
struct RectificationMaps {
  cv::Mat left_x, left_y, right_x, right_y;
};
RectificationMaps rectification_maps(const StereoCalibration& calibration);
// One camera's maps (in left_x / left_y).
RectificationMaps undistortion_maps(const MonoCalibration& calibration);

}  // namespace eyehand::rig::camera
