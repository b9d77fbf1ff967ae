#include "vision/chessboard_calibration.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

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

}  // namespace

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
                                         int min_pairs) {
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
  // Each camera alone first (k3 fixed: five coefficients overfit a lens this mild), then
  // the pair from those intrinsics, refined together.
  const int mono_flags = cv::CALIB_FIX_K3;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::calibrateCamera(object, left, r.image_size, r.M1, r.D1, rvecs, tvecs, mono_flags);
  cv::calibrateCamera(object, right, r.image_size, r.M2, r.D2, rvecs, tvecs, mono_flags);
  cv::Mat per_view;
  r.rms_px = cv::stereoCalibrate(object, left, right, r.M1, r.D1, r.M2, r.D2, r.image_size, r.R, r.T, r.E, r.F,
                                 per_view, cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_K3,
                                 cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-7));
  for (int i = 0; i < per_view.rows; ++i) {
    const double a = per_view.at<double>(i, 0), b = per_view.at<double>(i, 1);
    r.per_view_px.push_back(std::sqrt(0.5 * (a * a + b * b)));
  }
  cv::stereoRectify(r.M1, r.D1, r.M2, r.D2, r.image_size, r.R, r.T, r.R1, r.R2, r.P1, r.P2, r.Q,
                    cv::CALIB_ZERO_DISPARITY, 0);
  return r;
}

void write_stereo_calibration(const StereoCalibrationResult& r, const fs::path& file) {
  // Composed in memory (FileStorage reports no write error), written beside, checked, then
  // renamed: an interrupted or failed write never leaves a partial file under the name.
  // Below rig/, this cannot call rig/atomic_file.h's writer yet (it has no fsync).
  cv::FileStorage yml(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  yml << "image_width" << r.image_size.width << "image_height" << r.image_size.height;
  yml << "M1" << r.M1 << "D1" << r.D1 << "M2" << r.M2 << "D2" << r.D2;
  yml << "R" << r.R << "T" << r.T << "E" << r.E << "F" << r.F;
  yml << "R1" << r.R1 << "R2" << r.R2 << "P1" << r.P1 << "P2" << r.P2 << "Q" << r.Q;
  yml << "rms" << r.rms_px;
  const std::string text = yml.releaseAndGetString();
  const fs::path partial = file.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(file.string() + ": cannot write the calibration");
  }
  std::error_code ec;
  fs::rename(partial, file, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot write the calibration: " + ec.message());
}

cv::Mat rectified_pair_with_epipolar_lines(const StereoCalibrationResult& r, const ImagePair& pair, int spacing) {
  cv::Mat maps[4], eyes[2];
  cv::initUndistortRectifyMap(r.M1, r.D1, r.R1, r.P1, r.image_size, CV_16SC2, maps[0], maps[1]);
  cv::initUndistortRectifyMap(r.M2, r.D2, r.R2, r.P2, r.image_size, CV_16SC2, maps[2], maps[3]);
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
