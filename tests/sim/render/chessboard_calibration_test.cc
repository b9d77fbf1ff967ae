// Stereo calibration (vision/chessboard_calibration.h) on pairs the renderer draws: a
// textured chessboard in 14 poses before a stereo pair whose intrinsics and baseline
// are known, because they are the renderer's own camera. Calibration must give them
// back: fx, fy within 0.5 %, cx, cy within 1 px, the baseline within 1 mm.
#include "sim/render/calibration_board.h"
#include "tests/temp_dir.h"
#include "sim/render/renderer.h"

#include "model/robot_model.h"
#include "vision/chessboard_calibration.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>


#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace eyehand::render {
namespace {
namespace fs = std::filesystem;

constexpr double kSquare = 0.03;  // m (render::CalibrationBoard's default: 9 x 6 inner corners)

TEST(ChessboardCalibration, RecoversTheRenderedStereoCamera) {
  const eyehand::testing::TempDir tmp("chessboard_calibration");
  const fs::path dir = tmp.path();
  RenderOptions options;
  options.ground = false;
  options.specular = 0;
  options.ambient = 0.6;
  const CalibrationBoard board;
  Renderer renderer(calibration_board_model(board, dir), options);
  PinholeCamera camera = PinholeCamera::from_hfov(640, 480, 55.0 * M_PI / 180.0);
  camera.fy = 0.97 * camera.fx;  // not square, so that fx and fy are told apart
  camera.cx = 322.5;
  camera.cy = 236.0;
  const double baseline = 0.1;
  // The left eye at the origin looking along +z (optical frame = world), the right eye
  // B along +x.
  std::vector<vision::ImagePair> pairs;
  for (const auto& view : render_calibration_views(renderer, board, camera, baseline, 14, 11)) {
    pairs.push_back({std::to_string(pairs.size()), view.left, view.right});
  }
  const vision::StereoCalibrationResult r = vision::calibrate_stereo(pairs, vision::ChessboardSpec{{9, 6}, kSquare});
  // Some poses put part of the board outside one eye: those pairs are rejected.
  EXPECT_GE(r.used.size(), 10u) << "the board was not found in most pairs";
  std::printf("calibration from %zu pairs: RMS %.3f px, fx %.2f (%.2f), fy %.2f (%.2f), cx %.2f (%.2f), cy %.2f (%.2f), "
              "baseline %.5f (%.5f) m\n", r.used.size(), r.rms_px, r.M1.at<double>(0, 0), camera.fx,
              r.M1.at<double>(1, 1), camera.fy, r.M1.at<double>(0, 2), camera.cx, r.M1.at<double>(1, 2), camera.cy,
              r.baseline_m(), baseline);
  EXPECT_LT(r.rms_px, 0.3);
  for (const cv::Mat* M : {&r.M1, &r.M2}) {
    EXPECT_NEAR(M->at<double>(0, 0), camera.fx, 0.005 * camera.fx);
    EXPECT_NEAR(M->at<double>(1, 1), camera.fy, 0.005 * camera.fy);
    EXPECT_NEAR(M->at<double>(0, 2), camera.cx, 1.0);
    EXPECT_NEAR(M->at<double>(1, 2), camera.cy, 1.0);
  }
  EXPECT_NEAR(r.baseline_m(), baseline, 1e-3);
  EXPECT_NEAR(r.T.at<double>(0), -baseline, 1e-3) << "the right camera is at +x of the left: T (left to right) is -B";

#ifdef EYEHAND_PROGRAM
  // The command a lab runs on its camera's pairs does the same from files.
  for (const char* eye : {"left", "right"}) fs::create_directories(dir / "pairs" / eye);
  for (const auto& p : pairs) {
    ASSERT_TRUE(cv::imwrite((dir / "pairs" / "left" / (p.name + ".png")).string(), p.left));
    ASSERT_TRUE(cv::imwrite((dir / "pairs" / "right" / (p.name + ".png")).string(), p.right));
  }
  const std::string command = std::string(EYEHAND_PROGRAM) + " calibrate --pairs '" + (dir / "pairs").string() +
                              "' --board 9x6 --square 0.03 --out '" + (dir / "out").string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* f : {"stereo.yml", "report.md", "rectified.png", "per_pair_error.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / f)) << f;
  }
  cv::FileStorage written((dir / "out" / "stereo.yml").string(), cv::FileStorage::READ);
  cv::Mat M1;
  written["M1"] >> M1;
  EXPECT_NEAR(M1.at<double>(0, 0), camera.fx, 0.005 * camera.fx);
#endif

  // The written file is the format the camera backend reads, and holds the same numbers.
  vision::write_stereo_calibration(r, dir / "stereo.yml");
  cv::FileStorage back((dir / "stereo.yml").string(), cv::FileStorage::READ);
  cv::Mat P2;
  back["P2"] >> P2;
  EXPECT_NEAR(-P2.at<double>(0, 3) / P2.at<double>(0, 0), r.baseline_m(), 1e-9);
  EXPECT_EQ(static_cast<int>(back["image_width"]), 640);
}

TEST(ChessboardCalibration, TooFewBoardsIsAnErrorSayingHowManyWereFound) {
  vision::ImagePair blank{"blank.png", cv::Mat(120, 160, CV_8UC3, cv::Scalar(200, 200, 200)),
                          cv::Mat(120, 160, CV_8UC3, cv::Scalar(200, 200, 200))};
  try {
    vision::calibrate_stereo({blank, blank}, vision::ChessboardSpec{});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0 of 2 pairs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("blank.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(vision::ChessboardSpec({{6, 6}, 0.02}).validate(), std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::render
