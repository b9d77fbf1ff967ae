// Stereo calibration from image pairs of a chessboard, with OpenCV: corners found
// (findChessboardCorners, refined by cornerSubPix) in both images of a pair, then
// stereoCalibrate (both cameras' intrinsics and distortion and the pose of the right
// camera) and stereoRectify (the rectified pair the rig's camera publishes), with
// OpenCV's polynomial lens model or, for wide-angle lenses, its fisheye model
// (cv::fisheye). What a lab runs on its real camera, and what the tests run on pairs
// the simulator renders.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::vision {

// How the lenses distort, as OpenCV models it:
// - kPlain: k1 k2 p1 p2 (k3 fixed at 0: five coefficients overfit a mild lens), the ROS
//   plumb_bob model;
// - kRational: k1 k2 p1 p2 k3 k4 k5 k6 (CALIB_RATIONAL_MODEL), for stronger distortion;
// - kFisheye: the equidistant model of cv::fisheye, k1 k2 k3 k4, for lenses past about
//   120 degrees, where the polynomial ones fail.
enum class LensModel { kPlain, kRational, kFisheye };
const char* lens_model_name(LensModel model);  // "plain", "rational", "fisheye"
// Throws std::invalid_argument naming the text and the names there are.
LensModel lens_model_from_name(const std::string& name);
// The name a calibration file gives it (distortion_model): plumb_bob,
// rational_polynomial, fisheye; the opencv camera backend reads these.
const char* lens_model_file_name(LensModel model);

struct ChessboardSpec {
  cv::Size inner_corners{9, 6};  // corners where four squares meet, across x down
  double square_m = 0.025;       // side of one square, m
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct ImagePair {
  std::string name;  // for reports ("000012.png")
  cv::Mat left, right;  // 8-bit BGR or grey, the same size
};

struct StereoCalibrationResult {
  cv::Size image_size;
  LensModel model = LensModel::kPlain;
  cv::Mat M1, D1, M2, D2;  // intrinsics, distortion (the model's coefficients, in OpenCV's order)
  cv::Mat R, T, E, F;      // the right camera from the left; T in m (F empty for the fisheye model)
  cv::Mat R1, R2, P1, P2, Q;
  double rms_px = 0;                  // stereoCalibrate's RMS reprojection error
  std::vector<std::string> used;      // pairs whose board both eyes found
  std::vector<double> per_view_px;    // RMS reprojection error per used pair (both eyes)
  std::vector<std::string> rejected;  // pairs where an eye did not find the board
  double baseline_m() const;          // |T|
};

// Throws std::runtime_error when fewer than `min_pairs` pairs show the whole board in
// both eyes (naming how many did and which were rejected), or when the pairs differ
// in size (naming the pair).
StereoCalibrationResult calibrate_stereo(const std::vector<ImagePair>& pairs, const ChessboardSpec& board,
                                         int min_pairs = 6, LensModel model = LensModel::kPlain);

// Writes the result as an OpenCV FileStorage stereo file (image_width, image_height,
// distortion_model, M1 D1 M2 D2 R T E F R1 R2 P1 P2 Q, rms), the format the opencv
// camera backend reads. Throws std::runtime_error naming the file.
void write_stereo_calibration(const StereoCalibrationResult& result, const std::filesystem::path& file);

// The pair rectified with the result, side by side, with horizontal lines every
// `spacing` px: on a good calibration a feature lies on the same line in both eyes.
cv::Mat rectified_pair_with_epipolar_lines(const StereoCalibrationResult& result, const ImagePair& pair,
                                           int spacing = 24);

}  // namespace eyehand::vision
