// A stereo camera's calibration as labs keep it, read into rectification maps and the
// rectified pinhole the rig publishes (StereoSpec). Two formats:
//
// - OpenCV FileStorage (YAML or XML), as cv::stereoCalibrate / cv::stereoRectify and
//   OpenCV's stereo_calib sample write it: M1 D1 M2 D2 (intrinsics, distortion),
//   R T (the right camera from the left), R1 R2 P1 P2 (rectification); Q is optional.
//   The image size is the file's image_width / image_height (or imageSize) when given,
//   else the component's width / height.
// - A pair of ROS camera_info YAML files (left, right): image_width, image_height,
//   camera_matrix, distortion_coefficients, rectification_matrix, projection_matrix,
//   each {rows, cols, data}; the right camera's P[0][3] = -fx' B.
//
// The rectified spec is P1's focal lengths and principal point, and B = -P2[0][3] / P2[0][0].
#pragma once

#include "rig/stereo_camera.h"

#include <opencv2/core.hpp>

#include <filesystem>

namespace eyehand::rig::camera {

struct StereoCalibration {
  cv::Size image_size;           // per eye, px
  cv::Mat K1, D1, K2, D2;        // raw intrinsics (3x3) and distortion (1xN), CV_64F
  cv::Mat R1, R2, P1, P2;        // rectification (3x3) and rectified projection (3x4)
  StereoSpec rectified() const;  // the pinhole of the rectified pair
};

// Deepest nesting a calibration file may have (its matrices nest three levels): the
// text is measured before OpenCV's or yaml-cpp's parser sees it.
inline constexpr int kMaxCalibrationNesting = 64;

// Throws std::runtime_error naming the file and the key: unreadable file, not a regular
// file, larger than model::InputKind::kCalibration's limit, nested deeper than
// kMaxCalibrationNesting, a compressed (.gz) file, missing key, a matrix of the wrong size or with a non-finite entry, a right projection
// whose baseline is not positive, image sizes that differ between the two files.
StereoCalibration read_opencv_stereo_calibration(const std::filesystem::path& file, cv::Size fallback_size);
StereoCalibration read_ros_camera_info_pair(const std::filesystem::path& left, const std::filesystem::path& right);

// The per-eye maps for cv::remap (CV_16SC2 + CV_16UC1, built once).
struct RectificationMaps {
  cv::Mat left_x, left_y, right_x, right_y;
};
RectificationMaps rectification_maps(const StereoCalibration& calibration);

}  // namespace eyehand::rig::camera
