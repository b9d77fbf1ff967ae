// `eyehand calibrate` as a lab runs it on pairs named the way OpenCV's own samples name
// them (left01.png, right01.png in one folder), with the lens model it is asked for;
// pairs that do not match up are named. The pairs are drawn through a fisheye lens
// written out in tests/vision/synthetic_chessboard.h.
#include "tests/tools/program.h"
#include "tests/vision/synthetic_chessboard.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {
using namespace eyehand::testing;
namespace fs = std::filesystem;

TEST(CalibrateCommand, PairsOpenCvStyleNamesAndWritesTheLensModelItWasAskedFor) {
  TempDir tmp("calibrate_names");
  SyntheticLens lens;
  lens.k = {-0.02, 0.004, 0, 0, 0, 0};
  const LensRays rays = lens_rays(lens);
  int n = 0;
  for (const BoardPose& pose : board_poses(8, 0.28, 0.05)) {
    char name[32];
    std::snprintf(name, sizeof name, "%02d.png", ++n);
    ASSERT_TRUE(cv::imwrite((tmp.path() / (std::string("left") + name)).string(), render_chessboard(rays, pose, {9, 6}, 0.03)));
    ASSERT_TRUE(cv::imwrite((tmp.path() / (std::string("right") + name)).string(),
                            render_chessboard(rays, pose, {9, 6}, 0.03, 0.08)));
  }
  TempDir out_tmp("calibrate_names_out");  // apart from the pairs: an output may not lie inside an input
  const fs::path out = out_tmp.path() / "out";
  const Result r = run("calibrate --pairs " + quoted(tmp.path().string()) + " --board 9x6 --square 0.03 --model fisheye --out " +
                       quoted(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fisheye"), std::string::npos) << r.output;
  cv::FileStorage file((out / "stereo.yml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(file.isOpened());
  EXPECT_EQ(static_cast<std::string>(file["distortion_model"]), "fisheye");
  cv::Mat M1, D1;
  file["M1"] >> M1;
  file["D1"] >> D1;
  EXPECT_EQ(D1.total(), 4u);
  EXPECT_NEAR(M1.at<double>(0, 0), lens.fx, 0.01 * lens.fx);
  std::ifstream report(out / "report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("left01.png"), std::string::npos) << "pairs are named by their left image";
}

TEST(CalibrateCommand, AnImageWithoutItsPairIsNamedAndAnUnknownModelIsRefused) {
  TempDir tmp("calibrate_unpaired");
  const cv::Mat grey(24, 32, CV_8UC1, cv::Scalar(128));
  // OpenCV's naming in one folder: left02 has no right02.
  for (const char* f : {"left01.png", "right01.png", "left02.png"}) ASSERT_TRUE(cv::imwrite((tmp.path() / f).string(), grey));
  Result r = run("calibrate --pairs " + quoted(tmp.path().string()) + " --out " + quoted((tmp.path() / "o1").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("left02.png: no right image pairs with it"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("left01.png: no right"), std::string::npos) << r.output;
  // In left/ and right/ folders, by the name after the side: right/right03.png has no left.
  fs::create_directories(tmp.path() / "sides" / "left");
  fs::create_directories(tmp.path() / "sides" / "right");
  for (const char* f : {"left/left01.png", "right/right01.png", "right/right03.png"}) {
    ASSERT_TRUE(cv::imwrite((tmp.path() / "sides" / f).string(), grey));
  }
  r = run("calibrate --pairs " + quoted((tmp.path() / "sides").string()) + " --out " + quoted((tmp.path() / "o2").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("right03.png: no left image pairs with it"), std::string::npos) << r.output;
  r = run("calibrate --pairs " + quoted(tmp.path().string()) + " --model pinhole --out " + quoted((tmp.path() / "o3").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("pinhole"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "o3")) << "nothing is written for a refused command line";
}

}  // namespace
