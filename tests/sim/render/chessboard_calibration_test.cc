// Stereo calibration (vision/chessboard_calibration.h) on pairs the renderer draws: a
// textured chessboard in 14 poses before a stereo pair whose intrinsics and baseline
// are known, because they are the renderer's own camera. Calibration must give them
// back: fx, fy within 0.5 %, cx, cy within 1 px, the baseline within 1 mm.
#include "sim/render/renderer.h"

#include "model/robot_model.h"
#include "vision/chessboard_calibration.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace eyehand::render {
namespace {
namespace fs = std::filesystem;

constexpr int kSquaresX = 10, kSquaresY = 7;  // 9 x 6 inner corners
constexpr double kSquare = 0.03;              // m
constexpr int kTexelsPerSquare = 48;

// The board as a textured rectangle in its own x-y plane, one white square of margin
// round the checker, the first inner corner at the origin (as OpenCV counts them).
model::RobotModel board_model(const fs::path& dir) {
  fs::create_directories(dir);
  const int nx = kSquaresX + 2, ny = kSquaresY + 2;
  cv::Mat texture(ny * kTexelsPerSquare, nx * kTexelsPerSquare, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int y = 0; y < kSquaresY; ++y) {
    for (int x = 0; x < kSquaresX; ++x) {
      if ((x + y) % 2) continue;
      texture(cv::Rect((x + 1) * kTexelsPerSquare, (y + 1) * kTexelsPerSquare, kTexelsPerSquare, kTexelsPerSquare))
          .setTo(cv::Scalar(0, 0, 0));
    }
  }
  // Texture row 0 is the image top, v = 1; board y grows downward in the image like
  // OpenCV's corner rows, so v = 1 - y.
  EXPECT_TRUE(cv::imwrite((dir / "board.png").string(), texture));
  const double x0 = -2 * kSquare, y0 = -2 * kSquare;  // the square margin and the first square
  const double x1 = x0 + nx * kSquare, y1 = y0 + ny * kSquare;
  std::ofstream(dir / "board.mtl") << "newmtl board\nKd 1 1 1\nmap_Kd board.png\n";
  std::ofstream(dir / "board.obj") << "mtllib board.mtl\n"
                                   << "v " << x0 << " " << y0 << " 0\nv " << x1 << " " << y0 << " 0\n"
                                   << "v " << x1 << " " << y1 << " 0\nv " << x0 << " " << y1 << " 0\n"
                                   << "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nvn 0 0 -1\n"
                                   << "usemtl board\nf 1/1/1 3/3/1 2/2/1\nf 1/1/1 4/4/1 3/3/1\n";
  const std::string xml = "<robot name='board'><link name='board'><visual><geometry><mesh filename='" +
                          (dir / "board.obj").string() + "'/></geometry></visual></link></robot>";
  return model::parse_urdf(xml, dir, "board.urdf");
}

TEST(ChessboardCalibration, RecoversTheRenderedStereoCamera) {
  const fs::path dir = fs::temp_directory_path() / "eyehand_chessboard_calibration";
  fs::remove_all(dir);
  RenderOptions options;
  options.ground = false;
  options.specular = 0;
  options.ambient = 0.6;
  Renderer renderer(board_model(dir), options);
  PinholeCamera camera = PinholeCamera::from_hfov(640, 480, 55.0 * M_PI / 180.0);
  camera.fy = 0.97 * camera.fx;  // not square, so that fx and fy are told apart
  camera.cx = 322.5;
  camera.cy = 236.0;
  const double baseline = 0.1;
  // The left eye at the origin looking along +z (optical frame = world); the right
  // eye B along +x.
  const Eigen::Isometry3d left = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d right = Eigen::Isometry3d::Identity();
  right.translation().x() = baseline;

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> tilt(-0.45, 0.45), shift(-0.06, 0.06), depth(0.55, 0.8);
  std::vector<vision::ImagePair> pairs;
  for (int i = 0; i < 14; ++i) {
    Eigen::Isometry3d board = Eigen::Isometry3d::Identity();
    board.linear() = (Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()) *
                      Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(0.3 * tilt(rng), Eigen::Vector3d::UnitZ()))
                         .toRotationMatrix();
    // The board's centre, not its first corner, before the pair's midpoint.
    const Eigen::Vector3d centre(0.5 * kSquaresX * kSquare - kSquare, 0.5 * kSquaresY * kSquare - kSquare, 0);
    board.translation() = Eigen::Vector3d(0.5 * baseline + shift(rng), shift(rng), depth(rng)) - board.linear() * centre;
    vision::ImagePair p;
    p.name = std::to_string(i);
    p.left = renderer.render_color(camera, left, {board});
    p.right = renderer.render_color(camera, right, {board});
    pairs.push_back(p);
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
  fs::remove_all(dir);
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
