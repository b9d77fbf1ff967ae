#include "vision/chessboard_calibration.h"

#include "model/core/atomic_file.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace eyehand::vision {
namespace {
namespace fs = std::filesystem;

cv::Mat grey_of(const cv::Mat& image) {
  if (image.type() == CV_8UC1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

// The board's inner corners in one image, refined to subpixel; empty when not found whole.
std::vector<cv::Point2f> find_corners(const cv::Mat& image, const ChessboardSpec& board) {
  const cv::Mat grey = grey_of(image);
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCorners(grey, board.inner_corners, corners,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return {};
  }
  cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  return corners;
}

// Reprojection error (px, RMS over the corners) of one view through the fisheye model.
double fisheye_view_error(const std::vector<cv::Point3f>& object, const std::vector<cv::Point2f>& image,
                          const cv::Mat& rvec, const cv::Mat& tvec, const cv::Mat& K, const cv::Mat& D) {
  std::vector<cv::Point2f> projected;
  cv::fisheye::projectPoints(object, projected, rvec, tvec, K, D);
  double sum = 0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    const cv::Point2f d = projected[i] - image[i];
    sum += d.dot(d);
  }
  return std::sqrt(sum / static_cast<double>(image.size()));
}

// The fisheye model: each camera alone (its views' errors from these), then the pose of
// the right camera with both cameras' intrinsics held, then rectification. Holding the
// intrinsics is what OpenCV's fisheye stereo calibration does reliably; refining them
// together there often fails to converge.
void calibrate_fisheye_pair(const std::vector<std::vector<cv::Point3f>>& object,
                            const std::vector<std::vector<cv::Point2f>>& left,
                            const std::vector<std::vector<cv::Point2f>>& right, StereoCalibrationResult& r) {
  const int mono_flags = cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-9);
  std::vector<cv::Mat> rvecs_l, tvecs_l, rvecs_r, tvecs_r;
  cv::fisheye::calibrate(object, left, r.image_size, r.M1, r.D1, rvecs_l, tvecs_l, mono_flags, criteria);
  cv::fisheye::calibrate(object, right, r.image_size, r.M2, r.D2, rvecs_r, tvecs_r, mono_flags, criteria);
  r.rms_px = cv::fisheye::stereoCalibrate(object, left, right, r.M1, r.D1, r.M2, r.D2, r.image_size, r.R, r.T,
                                          cv::fisheye::CALIB_FIX_INTRINSIC, criteria);
  for (std::size_t i = 0; i < object.size(); ++i) {
    const double a = fisheye_view_error(object[i], left[i], rvecs_l[i], tvecs_l[i], r.M1, r.D1);
    const double b = fisheye_view_error(object[i], right[i], rvecs_r[i], tvecs_r[i], r.M2, r.D2);
    r.per_view_px.push_back(std::sqrt(0.5 * (a * a + b * b)));
  }
  r.R.convertTo(r.R, CV_64F);
  r.T = r.T.reshape(1, 3);
  r.T.convertTo(r.T, CV_64F);
  const double t0 = r.T.at<double>(0), t1 = r.T.at<double>(1), t2 = r.T.at<double>(2);
  const cv::Mat skew = (cv::Mat_<double>(3, 3) << 0, -t2, t1, t2, 0, -t0, -t1, t0, 0);
  r.E = skew * r.R;
  // cv::fisheye::stereoRectify picks the rectified focal length by undistorting the
  // image's border, which fitted k3 and k4 can send far off (3e-4 px was seen on a lens
  // of 150 px). The rectifying rotations do not depend on the distortion: the pinhole
  // stereoRectify on the intrinsics alone gives them, and a rectified pinhole of the
  // lenses' own focal length, which sees the middle of a fisheye's field at its scale.
  const cv::Mat none = cv::Mat::zeros(1, 4, CV_64F);
  cv::stereoRectify(r.M1, none, r.M2, none, r.image_size, r.R, r.T, r.R1, r.R2, r.P1, r.P2, r.Q, cv::CALIB_ZERO_DISPARITY,
                    0);
}

void rectify_map(const StereoCalibrationResult& r, int eye, cv::Mat& x, cv::Mat& y) {
  const cv::Mat& M = eye ? r.M2 : r.M1;
  const cv::Mat& D = eye ? r.D2 : r.D1;
  const cv::Mat& R = eye ? r.R2 : r.R1;
  const cv::Mat& P = eye ? r.P2 : r.P1;
  if (r.model == LensModel::kFisheye) {
    cv::fisheye::initUndistortRectifyMap(M, D, R, P, r.image_size, CV_16SC2, x, y);
  } else {
    cv::initUndistortRectifyMap(M, D, R, P, r.image_size, CV_16SC2, x, y);
  }
}

}  // namespace

const char* lens_model_name(LensModel model) {
  switch (model) {
    case LensModel::kPlain: return "plain";
    case LensModel::kRational: return "rational";
    case LensModel::kFisheye: return "fisheye";
  }
  return "?";
}

const char* lens_model_file_name(LensModel model) {
  switch (model) {
    case LensModel::kPlain: return "plumb_bob";
    case LensModel::kRational: return "rational_polynomial";
    case LensModel::kFisheye: return "fisheye";
  }
  return "?";
}

LensModel lens_model_from_name(const std::string& name) {
  for (const LensModel m : {LensModel::kPlain, LensModel::kRational, LensModel::kFisheye}) {
    if (name == lens_model_name(m)) return m;
  }
  throw std::invalid_argument("lens model '" + name + "': expected plain, rational or fisheye");
}

void ChessboardSpec::validate() const {
  if (inner_corners.width < 2 || inner_corners.height < 2) {
    throw std::invalid_argument("ChessboardSpec.inner_corners = " + std::to_string(inner_corners.width) + "x" +
                                std::to_string(inner_corners.height) + ": at least 2x2 inner corners");
  }
  if (inner_corners.width == inner_corners.height) {
    throw std::invalid_argument("ChessboardSpec.inner_corners: a square board (" + std::to_string(inner_corners.width) +
                                "x" + std::to_string(inner_corners.height) +
                                ") has no orientation; use one with different counts across and down");
  }
  if (!(square_m > 0 && std::isfinite(square_m))) {
    throw std::invalid_argument("ChessboardSpec.square_m = " + std::to_string(square_m) + " must be positive");
  }
}

double StereoCalibrationResult::baseline_m() const { return cv::norm(T); }

StereoCalibrationResult calibrate_stereo(const std::vector<ImagePair>& pairs, const ChessboardSpec& board,
                                         int min_pairs, LensModel model) {
  board.validate();
  StereoCalibrationResult r;
  std::vector<cv::Point3f> corners_3d;
  for (int y = 0; y < board.inner_corners.height; ++y) {
    for (int x = 0; x < board.inner_corners.width; ++x) {
      corners_3d.emplace_back(static_cast<float>(x * board.square_m), static_cast<float>(y * board.square_m), 0.0f);
    }
  }
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> left, right;
  for (const ImagePair& p : pairs) {
    if (p.left.empty() || p.right.empty() || p.left.size() != p.right.size()) {
      throw std::runtime_error("pair " + p.name + ": the two images are missing or differ in size");
    }
    if (r.image_size.area() == 0) r.image_size = p.left.size();
    if (p.left.size() != r.image_size) {
      throw std::runtime_error("pair " + p.name + " is " + std::to_string(p.left.cols) + "x" +
                               std::to_string(p.left.rows) + ", the first pair " + std::to_string(r.image_size.width) +
                               "x" + std::to_string(r.image_size.height));
    }
    auto l = find_corners(p.left, board), rr = find_corners(p.right, board);
    if (l.empty() || rr.empty()) {
      r.rejected.push_back(p.name);
      continue;
    }
    r.used.push_back(p.name);
    object.push_back(corners_3d);
    left.push_back(std::move(l));
    right.push_back(std::move(rr));
  }
  if (static_cast<int>(r.used.size()) < min_pairs) {
    std::string which;
    for (const auto& n : r.rejected) which += (which.empty() ? "" : ", ") + n;
    throw std::runtime_error("the board (" + std::to_string(board.inner_corners.width) + "x" +
                             std::to_string(board.inner_corners.height) + " inner corners) was found in both images of " +
                             std::to_string(r.used.size()) + " of " + std::to_string(pairs.size()) + " pairs; at least " +
                             std::to_string(min_pairs) + " are needed" + (which.empty() ? "" : " (not in: " + which + ")"));
  }
  r.model = model;
  if (model == LensModel::kFisheye) {
    calibrate_fisheye_pair(object, left, right, r);
  } else {
    // Each camera alone first, then the pair from those intrinsics, refined together.
    const int mono_flags = model == LensModel::kRational ? cv::CALIB_RATIONAL_MODEL : cv::CALIB_FIX_K3;
    std::vector<cv::Mat> rvecs, tvecs;
    cv::calibrateCamera(object, left, r.image_size, r.M1, r.D1, rvecs, tvecs, mono_flags);
    cv::calibrateCamera(object, right, r.image_size, r.M2, r.D2, rvecs, tvecs, mono_flags);
    cv::Mat per_view;
    r.rms_px = cv::stereoCalibrate(object, left, right, r.M1, r.D1, r.M2, r.D2, r.image_size, r.R, r.T, r.E, r.F,
                                   per_view, cv::CALIB_USE_INTRINSIC_GUESS | mono_flags,
                                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-7));
    for (int i = 0; i < per_view.rows; ++i) {
      const double a = per_view.at<double>(i, 0), b = per_view.at<double>(i, 1);
      r.per_view_px.push_back(std::sqrt(0.5 * (a * a + b * b)));
    }
    // stereoCalibrate hands back 14 coefficients whatever the model: keep the model's own.
    const int kept = model == LensModel::kRational ? 8 : 5;
    for (cv::Mat* D : {&r.D1, &r.D2}) *D = D->reshape(1, 1).colRange(0, std::min(kept, static_cast<int>(D->total()))).clone();
    cv::stereoRectify(r.M1, r.D1, r.M2, r.D2, r.image_size, r.R, r.T, r.R1, r.R2, r.P1, r.P2, r.Q,
                      cv::CALIB_ZERO_DISPARITY, 0);
  }
  return r;
}

void write_stereo_calibration(const StereoCalibrationResult& r, const fs::path& file) {
  // Composed in memory (FileStorage reports no write error), then published whole: an
  // interrupted or failed write never leaves a partial file under the name.
  cv::FileStorage yml(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  yml << "image_width" << r.image_size.width << "image_height" << r.image_size.height;
  yml << "distortion_model" << lens_model_file_name(r.model);
  yml << "M1" << r.M1 << "D1" << r.D1 << "M2" << r.M2 << "D2" << r.D2;
  yml << "R" << r.R << "T" << r.T << "E" << r.E;
  if (!r.F.empty()) yml << "F" << r.F;
  yml << "R1" << r.R1 << "R2" << r.R2 << "P1" << r.P1 << "P2" << r.P2 << "Q" << r.Q;
  yml << "rms" << r.rms_px;
  const std::string text = yml.releaseAndGetString();
  try {
    write_file_atomic(file, text);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file.string() + ": cannot write the calibration: " + e.what());
  }
}

cv::Mat rectified_pair_with_epipolar_lines(const StereoCalibrationResult& r, const ImagePair& pair, int spacing) {
  cv::Mat maps[4], eyes[2];
  rectify_map(r, 0, maps[0], maps[1]);
  rectify_map(r, 1, maps[2], maps[3]);
  const cv::Mat* in[2] = {&pair.left, &pair.right};
  for (int e = 0; e < 2; ++e) {
    cv::Mat bgr = in[e]->type() == CV_8UC1 ? cv::Mat() : *in[e];
    if (bgr.empty()) cv::cvtColor(*in[e], bgr, cv::COLOR_GRAY2BGR);
    cv::remap(bgr, eyes[e], maps[2 * e], maps[2 * e + 1], cv::INTER_LINEAR);
  }
  cv::Mat both;
  cv::hconcat(eyes[0], eyes[1], both);
  for (int y = spacing / 2; y < both.rows; y += spacing) {
    cv::line(both, {0, y}, {both.cols - 1, y}, cv::Scalar(0, 200, 0), 1, cv::LINE_AA);
  }
  return both;
}

}  // namespace eyehand::vision
