// Stereo calibration with each lens model (vision/chessboard_calibration.h) on chessboard
// pairs drawn through lenses written out in tests/vision/synthetic_chessboard.h: a
// fisheye and a rational-polynomial pair whose intrinsics and baseline are known. Each
// model must give them back, and its rectification must put each corner on the same
// row in both eyes, found again in the rectified images.
#include "tests/vision/synthetic_chessboard.h"

#include "vision/chessboard_calibration.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace eyehand::vision {
namespace {
using eyehand::testing::SyntheticLens;

constexpr double kSquare = 0.03, kBaseline = 0.08;

std::vector<ImagePair> pairs_through(const SyntheticLens& lens, int views, double depth, double spread) {
  std::vector<ImagePair> pairs;
  const eyehand::testing::LensRays rays = eyehand::testing::lens_rays(lens);
  for (const auto& pose : eyehand::testing::board_poses(views, depth, spread)) {
    ImagePair p;
    p.name = std::to_string(pairs.size());
    p.left = eyehand::testing::render_chessboard(rays, pose, {9, 6}, kSquare);
    p.right = eyehand::testing::render_chessboard(rays, pose, {9, 6}, kSquare, kBaseline);
    pairs.push_back(std::move(p));
  }
  return pairs;
}

// The largest row difference of the board's corners between the rectified eyes, px.
double rectified_row_error(const StereoCalibrationResult& r, const ImagePair& pair) {
  const cv::Mat both = rectified_pair_with_epipolar_lines(r, pair, 10000);  // lines off the image
  const int w = r.image_size.width;
  cv::Mat grey[2];
  for (int e = 0; e < 2; ++e) cv::cvtColor(both(cv::Rect(e * w, 0, w, both.rows)), grey[e], cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> corners[2];
  for (int e = 0; e < 2; ++e) {
    if (!cv::findChessboardCorners(grey[e], {9, 6}, corners[e])) return -1;
    cv::cornerSubPix(grey[e], corners[e], {5, 5}, {-1, -1}, {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3});
  }
  double worst = 0;
  for (std::size_t i = 0; i < corners[0].size(); ++i) worst = std::max(worst, double(std::abs(corners[0][i].y - corners[1][i].y)));
  return worst;
}

void expect_recovered(const StereoCalibrationResult& r, const SyntheticLens& lens, const char* what) {
  std::printf("%s: %zu pairs, RMS %.3f px, fx %.2f (%.2f), fy %.2f (%.2f), cx %.2f (%.2f), cy %.2f (%.2f), B %.5f (%.5f) m\n",
              what, r.used.size(), r.rms_px, r.M1.at<double>(0, 0), lens.fx, r.M1.at<double>(1, 1), lens.fy,
              r.M1.at<double>(0, 2), lens.cx, r.M1.at<double>(1, 2), lens.cy, r.baseline_m(), kBaseline);
  EXPECT_LT(r.rms_px, 0.15) << what;
  for (const cv::Mat* M : {&r.M1, &r.M2}) {
    EXPECT_NEAR(M->at<double>(0, 0), lens.fx, 0.01 * lens.fx) << what;
    EXPECT_NEAR(M->at<double>(1, 1), lens.fy, 0.01 * lens.fy) << what;
    EXPECT_NEAR(M->at<double>(0, 2), lens.cx, 1.5) << what;
    EXPECT_NEAR(M->at<double>(1, 2), lens.cy, 1.5) << what;
  }
  EXPECT_NEAR(r.baseline_m(), kBaseline, 1e-3) << what;
}

TEST(LensModels, TheFisheyeModelRecoversAFisheyePairAndRectifiesItsRows) {
  SyntheticLens lens;  // equidistant, 150 px per rad: about 120 degrees across the 320 px image
  lens.k = {-0.02, 0.004, 0, 0, 0, 0};
  const auto pairs = pairs_through(lens, 8, 0.28, 0.05);
  const StereoCalibrationResult r = calibrate_stereo(pairs, ChessboardSpec{{9, 6}, kSquare}, 6, LensModel::kFisheye);
  expect_recovered(r, lens, "fisheye");
  ASSERT_EQ(r.D1.total(), 4u);
  // The coefficients trade against each other; the mapping they make is what must agree:
  // where a ray theta off the axis lands, px from the centre, out to 34 degrees (about
  // where the views' corners reach; past them a fit says nothing).
  for (const double theta : {0.15, 0.3, 0.45, 0.6}) {
    const double t2 = theta * theta;
    double k[4];
    for (int i = 0; i < 4; ++i) k[i] = r.D1.at<double>(i);
    const double fitted = r.M1.at<double>(0, 0) * theta * (1 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
    EXPECT_NEAR(fitted, lens.fx * lens.distorted(theta), 0.5) << "theta " << theta;
  }
  const double rows = rectified_row_error(r, pairs[0]);
  EXPECT_GE(rows, 0) << "the board is not found in the rectified pair";
  EXPECT_LT(rows, 0.5);
}

TEST(LensModels, TheRationalModelRecoversARationalPolynomialPair) {
  SyntheticLens lens;
  lens.fisheye = false;
  lens.fx = 250, lens.fy = 246, lens.cx = 158.5, lens.cy = 121.0;
  lens.k = {-0.3, 0.12, 0, 0.05, 0.02, 0};
  const auto pairs = pairs_through(lens, 8, 0.55, 0.1);
  const StereoCalibrationResult r = calibrate_stereo(pairs, ChessboardSpec{{9, 6}, kSquare}, 6, LensModel::kRational);
  expect_recovered(r, lens, "rational");
  EXPECT_EQ(r.D1.total(), 8u);
  const double rows = rectified_row_error(r, pairs[0]);
  EXPECT_GE(rows, 0);
  EXPECT_LT(rows, 0.3);
}

TEST(LensModels, NamesAreTheCommandLinesAndUnknownOnesSaySo) {
  EXPECT_EQ(lens_model_from_name("fisheye"), LensModel::kFisheye);
  EXPECT_EQ(lens_model_from_name("rational"), LensModel::kRational);
  EXPECT_EQ(lens_model_from_name("plain"), LensModel::kPlain);
  EXPECT_STREQ(lens_model_file_name(LensModel::kRational), "rational_polynomial");
  try {
    lens_model_from_name("pinhole");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pinhole"), std::string::npos);
  }
}

}  // namespace
}  // namespace eyehand::vision
