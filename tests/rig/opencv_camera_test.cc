// The "opencv" stereo camera backend on real files OpenCV reads: image sequences (two
// streams grabbed together), a side-by-side MJPEG video, both calibration formats and
// the rectification they ask for, checked against a distortion model written out here.
#include "tests/rig/rig_test_support.h"

#include "rig/rig.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>

namespace eyehand::rig::testing {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr int kW = 160, kH = 120, kFrames = 5;

// Frame `i` of one eye: a grey gradient with a red disc that moves with i and differs
// between the eyes, so a swapped eye or a skipped frame shows.
cv::Mat eye_image(int i, int eye) {
  cv::Mat img(kH, kW, CV_8UC3);
  for (int y = 0; y < kH; ++y) img.row(y).setTo(cv::Scalar(40 + y, 60 + y / 2, 80));
  cv::circle(img, {40 + 12 * i - 8 * eye, 50 + 4 * i}, 9, cv::Scalar(20, 20, 240), cv::FILLED);
  return img;
}

RigConfig load(const fs::path& dir, const std::string& camera) {
  const fs::path file = dir / "camera.yaml";
  std::ofstream(file) << "name: camera\ncomponents:\n  stereo: {backend: opencv, " << camera << "}\n";
  return load_rig_config(file);
}

void write_sequences(const fs::path& dir) {
  fs::create_directories(dir / "left");
  fs::create_directories(dir / "right");
  char name[32];
  for (int i = 0; i < kFrames; ++i) {
    std::snprintf(name, sizeof name, "%06d.png", i);
    ASSERT_TRUE(cv::imwrite((dir / "left" / name).string(), eye_image(i, 0)));
    ASSERT_TRUE(cv::imwrite((dir / "right" / name).string(), eye_image(i, 1)));
  }
}

TEST(OpenCvCamera, ImageSequencesGiveEveryFrameInOrderThenSayTheyEnded) {
  TempDir tmp("opencv_sequences");
  write_sequences(tmp.path());
  Rig rig(load(tmp.path(), "api: images, left: left/%06d.png, right: right/%06d.png, width: 160, height: 120, "
                           "fx: 150, baseline: 0.06"));
  rig.activate();
  EXPECT_EQ(rig.stereo().spec().fx, 150);
  EXPECT_EQ(rig.stereo().spec().fy, 150);
  EXPECT_EQ(rig.stereo().spec().cx, 79.5);
  std::int64_t last_ns = 0;
  for (int i = 0; i < kFrames; ++i) {
    ASSERT_TRUE(rig.step());
    Observation obs;
    ASSERT_TRUE(rig.observe(obs)) << obs.frame_status;
    ASSERT_TRUE(obs.has_frame);
    EXPECT_EQ(cv::norm(obs.frame.left, eye_image(i, 0), cv::NORM_INF), 0) << "frame " << i;
    EXPECT_EQ(cv::norm(obs.frame.right, eye_image(i, 1), cv::NORM_INF), 0) << "frame " << i;
    EXPECT_EQ(obs.frame.stamp.sequence, static_cast<std::uint64_t>(i + 1));
    EXPECT_EQ(obs.frame.stamp.domain, ClockDomain::kHostSteady);
    EXPECT_GT(obs.frame.stamp.time_ns, last_ns);
    last_ns = obs.frame.stamp.time_ns;
    // A second read in the same tick has no new frame: stale, same sequence.
    StereoFrame again;
    const Status s = rig.stereo().read(again);
    EXPECT_EQ(s.code(), StatusCode::kStale) << s;
    EXPECT_EQ(again.stamp.sequence, obs.frame.stamp.sequence);
  }
  rig.step();
  StereoFrame after;
  const Status end = rig.stereo().read(after);
  EXPECT_EQ(end.code(), StatusCode::kNoData);
  EXPECT_THAT(end.message(), HasSubstr("left/%06d.png"));
  rig.cleanup();
}

TEST(OpenCvCamera, ASideBySideVideoIsSplitIntoTheTwoEyes) {
  TempDir tmp("opencv_side_by_side");
  const fs::path video = tmp.path() / "pair.avi";
  {
    cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(2 * kW, kH));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < kFrames; ++i) {
      cv::Mat both;
      cv::hconcat(eye_image(i, 0), eye_image(i, 1), both);
      writer.write(both);
    }
  }
  Rig rig(load(tmp.path(), "source: pair.avi, width: 160, height: 120, fx: 150, fy: 140, baseline: 0.06"));
  rig.activate();
  for (int i = 0; i < kFrames; ++i) {
    ASSERT_TRUE(rig.step());
    Observation obs;
    ASSERT_TRUE(rig.observe(obs)) << obs.frame_status;
    // MJPEG is lossy: close, not equal; the other eye or frame is far.
    auto mean_difference = [](const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1) / a.total() / 3; };
    EXPECT_LT(mean_difference(obs.frame.left, eye_image(i, 0)), 3.0) << "frame " << i;
    EXPECT_LT(mean_difference(obs.frame.right, eye_image(i, 1)), 3.0) << "frame " << i;
    EXPECT_GT(cv::norm(obs.frame.left, eye_image(i, 1), cv::NORM_INF), 100) << "the eyes are told apart";
  }
  rig.cleanup();
}

// A calibration with radial distortion k1 and known rectified intrinsics: a dot drawn
// in the raw image where the distortion model below puts a rectified pixel must come
// out of the backend's rectification at that pixel.
struct Intrinsics {
  double fx = 170, fy = 165, cx = 81.0, cy = 58.5;  // raw cameras
  double k1 = -0.25;
  double f_rect = 150, cx_rect = 79.5, cy_rect = 59.5, baseline = 0.065;
};

// Where rectified pixel (u, v) is in the raw image (R = I): normalise by the rectified
// pinhole, distort radially, project with the raw intrinsics.
cv::Point2d raw_pixel(const Intrinsics& c, double u, double v) {
  const double x = (u - c.cx_rect) / c.f_rect, y = (v - c.cy_rect) / c.f_rect;
  const double s = 1 + c.k1 * (x * x + y * y);
  return {c.fx * x * s + c.cx, c.fy * y * s + c.cy};
}

void write_opencv_calibration(const fs::path& file, const Intrinsics& c, bool with_p2 = true) {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  const cv::Mat D = (cv::Mat_<double>(1, 5) << c.k1, 0, 0, 0, 0);
  const cv::Mat P1 = (cv::Mat_<double>(3, 4) << c.f_rect, 0, c.cx_rect, 0, 0, c.f_rect, c.cy_rect, 0, 0, 0, 1, 0);
  cv::Mat P2 = P1.clone();
  P2.at<double>(0, 3) = -c.f_rect * c.baseline;
  fs << "image_width" << kW << "image_height" << kH;
  fs << "M1" << K << "D1" << D << "M2" << K << "D2" << D;
  fs << "R" << cv::Mat::eye(3, 3, CV_64F) << "T" << (cv::Mat_<double>(3, 1) << -c.baseline, 0, 0);
  fs << "R1" << cv::Mat::eye(3, 3, CV_64F) << "R2" << cv::Mat::eye(3, 3, CV_64F) << "P1" << P1;
  if (with_p2) fs << "P2" << P2;
}

cv::Point2d bright_centroid(const cv::Mat& bgr) {
  cv::Mat grey, mask;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, mask, 128, 255, cv::THRESH_BINARY);
  const cv::Moments m = cv::moments(mask, true);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

TEST(OpenCvCamera, AnOpenCvCalibrationRectifiesWhereTheDistortionModelSays) {
  TempDir tmp("opencv_calibration");
  const Intrinsics c;
  write_opencv_calibration(tmp.path() / "stereo.yml", c);
  // Dots at rectified pixels near the corners, where the distortion is largest.
  const cv::Point2d targets[] = {{25, 20}, {135, 25}, {30, 100}, {140, 95}, {80, 60}};
  fs::create_directories(tmp.path() / "raw");
  for (int i = 0; i < 5; ++i) {
    cv::Mat raw(kH, kW, CV_8UC3, cv::Scalar(30, 30, 30));
    const cv::Point2d p = raw_pixel(c, targets[i].x, targets[i].y);
    cv::circle(raw, cv::Point(static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))), 3 * 16,
               cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA, 4);
    ASSERT_TRUE(cv::imwrite((tmp.path() / "raw" / ("left_" + std::to_string(i) + ".png")).string(), raw));
    ASSERT_TRUE(cv::imwrite((tmp.path() / "raw" / ("right_" + std::to_string(i) + ".png")).string(), raw));
  }
  Rig rig(load(tmp.path(), "api: images, left: raw/left_%d.png, right: raw/right_%d.png, calibration: stereo.yml"));
  rig.activate();
  const StereoSpec spec = rig.stereo().spec();
  EXPECT_DOUBLE_EQ(spec.fx, c.f_rect);
  EXPECT_DOUBLE_EQ(spec.fy, c.f_rect);
  EXPECT_DOUBLE_EQ(spec.cx, c.cx_rect);
  EXPECT_DOUBLE_EQ(spec.cy, c.cy_rect);
  EXPECT_NEAR(spec.baseline_m, c.baseline, 1e-12);
  EXPECT_EQ(spec.width, kW);
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(rig.step());
    Observation obs;
    ASSERT_TRUE(rig.observe(obs)) << obs.frame_status;
    for (const cv::Mat* eye : {&obs.frame.left, &obs.frame.right}) {
      const cv::Point2d found = bright_centroid(*eye);
      EXPECT_NEAR(found.x, targets[i].x, 0.3) << "dot " << i;
      EXPECT_NEAR(found.y, targets[i].y, 0.3) << "dot " << i;
    }
    // Without rectification the dot is where the raw image has it, pixels away.
    const cv::Point2d raw = raw_pixel(c, targets[i].x, targets[i].y);
    if (i < 4) EXPECT_GT(std::hypot(raw.x - targets[i].x, raw.y - targets[i].y), 2.0) << "dot " << i;
  }
  rig.cleanup();
}

// The same with the fisheye model, as `eyehand calibrate --model fisheye` writes it: a
// ray theta off the axis lands theta (1 + k1 theta^2 + k2 theta^4) focal lengths from the
// principal point (the equidistant model written out here, not OpenCV's).
TEST(OpenCvCamera, AFisheyeCalibrationRectifiesWhereTheEquidistantModelSays) {
  TempDir tmp("opencv_fisheye");
  const double fx = 95, fy = 93, cx = 80.5, cy = 60.0, k1 = -0.03, k2 = 0.01;
  const double f_rect = 80, cx_rect = 79.5, cy_rect = 59.5, baseline = 0.07;
  {
    cv::FileStorage out((tmp.path() / "fisheye.yml").string(), cv::FileStorage::WRITE);
    const cv::Mat K = (cv::Mat_<double>(3, 3) << fx, 0, cx, 0, fy, cy, 0, 0, 1);
    const cv::Mat D = (cv::Mat_<double>(1, 4) << k1, k2, 0, 0);
    const cv::Mat P1 = (cv::Mat_<double>(3, 4) << f_rect, 0, cx_rect, 0, 0, f_rect, cy_rect, 0, 0, 0, 1, 0);
    cv::Mat P2 = P1.clone();
    P2.at<double>(0, 3) = -f_rect * baseline;
    out << "image_width" << kW << "image_height" << kH << "distortion_model" << "fisheye";
    out << "M1" << K << "D1" << D << "M2" << K << "D2" << D;
    out << "R" << cv::Mat::eye(3, 3, CV_64F) << "T" << (cv::Mat_<double>(3, 1) << -baseline, 0, 0);
    out << "R1" << cv::Mat::eye(3, 3, CV_64F) << "R2" << cv::Mat::eye(3, 3, CV_64F) << "P1" << P1 << "P2" << P2;
  }
  const cv::Point2d targets[] = {{20, 18}, {140, 22}, {25, 100}, {138, 98}, {80, 60}};
  fs::create_directories(tmp.path() / "raw");
  for (int i = 0; i < 5; ++i) {
    const double x = (targets[i].x - cx_rect) / f_rect, y = (targets[i].y - cy_rect) / f_rect, r = std::hypot(x, y);
    const double theta = std::atan(r), t2 = theta * theta;
    const double s = r > 0 ? theta * (1 + k1 * t2 + k2 * t2 * t2) / r : 1;
    cv::Mat raw(kH, kW, CV_8UC3, cv::Scalar(30, 30, 30));
    cv::circle(raw, cv::Point(static_cast<int>(std::lround((fx * x * s + cx) * 16)), static_cast<int>(std::lround((fy * y * s + cy) * 16))),
               2 * 16, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA, 4);
    ASSERT_TRUE(cv::imwrite((tmp.path() / "raw" / ("l" + std::to_string(i) + ".png")).string(), raw));
    ASSERT_TRUE(cv::imwrite((tmp.path() / "raw" / ("r" + std::to_string(i) + ".png")).string(), raw));
  }
  Rig rig(load(tmp.path(), "api: images, left: raw/l%d.png, right: raw/r%d.png, calibration: fisheye.yml"));
  rig.activate();
  EXPECT_DOUBLE_EQ(rig.stereo().spec().fx, f_rect);
  EXPECT_NEAR(rig.stereo().spec().baseline_m, baseline, 1e-12);
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(rig.step());
    Observation obs;
    ASSERT_TRUE(rig.observe(obs)) << obs.frame_status;
    const cv::Point2d found = bright_centroid(obs.frame.left);
    // The dot is drawn 2 px wide where the rectified image stretches the raw one (about
    // 1.5x at the corners), so its centroid lags a little where the stretch changes fastest.
    EXPECT_NEAR(found.x, targets[i].x, 0.35) << "dot " << i;
    EXPECT_NEAR(found.y, targets[i].y, 0.35) << "dot " << i;
  }
  rig.cleanup();
}

void write_camera_info(const fs::path& file, double tx) {
  std::ofstream(file) << "image_width: 160\nimage_height: 120\ncamera_name: eye\n"
                         "camera_matrix: {rows: 3, cols: 3, data: [150, 0, 79.5, 0, 150, 59.5, 0, 0, 1]}\n"
                         "distortion_model: plumb_bob\n"
                         "distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n"
                         "rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n"
                         "projection_matrix: {rows: 3, cols: 4, data: [148, 0, 80.5, "
                      << tx << ", 0, 147, 60.5, 0, 0, 0, 1, 0]}\n";
}

TEST(OpenCvCamera, RosCameraInfoFilesGiveTheRectifiedPinholeAndBaseline) {
  TempDir tmp("opencv_camera_info");
  write_sequences(tmp.path());
  write_camera_info(tmp.path() / "left.yaml", 0.0);
  write_camera_info(tmp.path() / "right.yaml", -148 * 0.07);
  Rig rig(load(tmp.path(), "api: images, left: left/%06d.png, right: right/%06d.png, "
                           "calibration: {left: left.yaml, right: right.yaml}"));
  rig.configure();
  const StereoSpec spec = rig.stereo().spec();
  EXPECT_DOUBLE_EQ(spec.fx, 148);
  EXPECT_DOUBLE_EQ(spec.fy, 147);
  EXPECT_DOUBLE_EQ(spec.cx, 80.5);
  EXPECT_DOUBLE_EQ(spec.cy, 60.5);
  EXPECT_NEAR(spec.baseline_m, 0.07, 1e-12);
  rig.cleanup();
}

TEST(OpenCvCamera, BadInputIsAnErrorNamingTheFileAndTheKey) {
  TempDir tmp("opencv_bad");
  write_sequences(tmp.path());
  const Intrinsics c;
  write_opencv_calibration(tmp.path() / "no_p2.yml", c, false);
  write_opencv_calibration(tmp.path() / "stereo.yml", c);
  std::ofstream(tmp.path() / "garbage.yml") << "\x01\x02 not a calibration {{{";
  write_camera_info(tmp.path() / "left.yaml", 0.0);
  write_camera_info(tmp.path() / "wrong_sign.yaml", +148 * 0.07);
  const std::string streams = "api: images, left: left/%06d.png, right: right/%06d.png, ";
  struct Case {
    std::string camera;
    std::vector<std::string> said;
  };
  const Case cases[] = {
      {streams + "calibration: no_p2.yml", {"calibration", "no_p2.yml", "P2", "missing"}},
      {streams + "calibration: garbage.yml", {"calibration", "garbage.yml"}},
      {streams + "calibration: absent.yml", {"calibration", "absent.yml", "does not exist"}},
      {streams + "calibration: {left: left.yaml, right: wrong_sign.yaml}", {"wrong_sign.yaml", "projection_matrix", "baseline"}},
      {streams + "calibration: stereo.yml, fx: 100", {"fx", "calibration"}},
      {"source: a.avi, left: b.avi, right: c.avi, width: 160, height: 120, fx: 150, baseline: 0.06", {"source", "left:"}},
      {streams + "width: 160, height: 120, baseline: 0.06", {"fx", "missing"}},
      {"api: cinema, left: left/%06d.png, right: right/%06d.png, width: 160, height: 120, fx: 150, baseline: 0.06",
       {"api", "cinema"}},
  };
  for (const Case& k : cases) {
    try {
      Rig rig(load(tmp.path(), k.camera));
      rig.configure();
      ADD_FAILURE() << "accepted: " << k.camera;
    } catch (const std::exception& e) {
      for (const std::string& s : k.said) EXPECT_THAT(e.what(), HasSubstr(s)) << k.camera;
    }
  }
  // A source that does not exist fails at configure, naming it.
  Rig missing(load(tmp.path(), "api: images, left: nowhere/%06d.png, right: right/%06d.png, width: 160, height: 120, "
                               "fx: 150, baseline: 0.06"));
  EXPECT_THAT([&] { missing.configure(); }, ::testing::Throws<std::exception>());
  try {
    missing.configure();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("nowhere/%06d.png"));
  }
}

// A calibration OpenCV reads without complaint but no camera has: each must be refused
// at configure, naming the file and the field, instead of giving rectified frames that
// look plausible.
void write_calibration_with(const fs::path& file, const std::function<void(std::map<std::string, cv::Mat>&)>& edit,
                            int width = kW, int height = kH) {
  const Intrinsics c;
  std::map<std::string, cv::Mat> m;
  m["M1"] = (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  m["M2"] = m["M1"].clone();
  m["D1"] = (cv::Mat_<double>(1, 5) << c.k1, 0, 0, 0, 0);
  m["D2"] = m["D1"].clone();
  m["R"] = cv::Mat::eye(3, 3, CV_64F);
  m["T"] = (cv::Mat_<double>(3, 1) << -c.baseline, 0, 0);
  m["R1"] = cv::Mat::eye(3, 3, CV_64F);
  m["R2"] = cv::Mat::eye(3, 3, CV_64F);
  m["P1"] = (cv::Mat_<double>(3, 4) << c.f_rect, 0, c.cx_rect, 0, 0, c.f_rect, c.cy_rect, 0, 0, 0, 1, 0);
  m["P2"] = m["P1"].clone();
  m["P2"].at<double>(0, 3) = -c.f_rect * c.baseline;
  edit(m);
  cv::FileStorage out(file.string(), cv::FileStorage::WRITE);
  out << "image_width" << width << "image_height" << height;
  for (const char* key : {"M1", "D1", "M2", "D2", "R", "T", "R1", "R2", "P1", "P2"}) out << key << m[key];
}

TEST(OpenCvCamera, ACalibrationNoCameraHasIsRefusedNamingTheFileAndTheField) {
  TempDir tmp("opencv_calibration_checks");
  write_sequences(tmp.path());
  const double kTurn = 0.3;  // rad, about z
  const cv::Mat turned = (cv::Mat_<double>(3, 3) << std::cos(kTurn), -std::sin(kTurn), 0, std::sin(kTurn), std::cos(kTurn), 0, 0, 0, 1);
  struct Case {
    const char* file;
    std::function<void(std::map<std::string, cv::Mat>&)> edit;
    std::vector<std::string> said;
  };
  const Case cases[] = {
      {"fx_zero.yml", [](auto& m) { m["M1"].template at<double>(0, 0) = 0; }, {"fx_zero.yml", "M1", "fx", "positive"}},
      {"fx_negative.yml", [](auto& m) { m["M1"].template at<double>(0, 0) = -170; }, {"fx_negative.yml", "M1", "fx"}},
      {"m1_zero.yml", [](auto& m) { m["M1"] = cv::Mat::zeros(3, 3, CV_64F); }, {"m1_zero.yml", "M1", "fx"}},
      {"fy_zero.yml", [](auto& m) { m["M2"].template at<double>(1, 1) = 0; }, {"fy_zero.yml", "M2", "fy"}},
      {"cx_outside.yml", [](auto& m) { m["M2"].template at<double>(0, 2) = 900; }, {"cx_outside.yml", "M2", "cx"}},
      {"r1_zero.yml", [](auto& m) { m["R1"] = cv::Mat::zeros(3, 3, CV_64F); }, {"r1_zero.yml", "R1", "not a rotation"}},
      {"r2_reflection.yml", [](auto& m) { m["R2"].template at<double>(2, 2) = -1; }, {"r2_reflection.yml", "R2", "determinant"}},
      {"r_not_rotation.yml", [](auto& m) { m["R"] *= 2; }, {"r_not_rotation.yml", "R:", "not a rotation"}},
      // Rotations each, but R1 and R2 do not rectify the pair R says (R2 R != R1).
      {"r2_inconsistent.yml", [&](auto& m) { m["R2"] = turned; }, {"r2_inconsistent.yml", "R2", "R1"}},
      {"p2_negative_fx.yml",
       [](auto& m) {
         m["P2"].template at<double>(0, 0) = -150;  // the baseline -P[0][3] / fx still comes out positive
         m["P2"].template at<double>(0, 3) = 150 * 0.065;
       },
       {"p2_negative_fx.yml", "P2", "fx"}},
      {"p2_other_cy.yml", [](auto& m) { m["P2"].template at<double>(1, 2) = 70; }, {"p2_other_cy.yml", "P2", "cy", "left"}},
      {"p1_offset.yml", [](auto& m) { m["P1"].template at<double>(0, 3) = -5; }, {"p1_offset.yml", "P1", "origin"}},
      {"p2_vertical.yml", [](auto& m) { m["P2"].template at<double>(1, 3) = -9; }, {"p2_vertical.yml", "P2", "horizontal"}},
      {"baseline_not_t.yml", [](auto& m) { m["T"].template at<double>(0) = -0.2; }, {"baseline_not_t.yml", "P2", "|T|"}},
  };
  for (const Case& k : cases) {
    write_calibration_with(tmp.path() / k.file, k.edit);
    try {
      Rig rig(load(tmp.path(), std::string("api: images, left: left/%06d.png, right: right/%06d.png, calibration: ") + k.file));
      rig.configure();
      ADD_FAILURE() << "accepted: " << k.file;
    } catch (const std::exception& e) {
      EXPECT_THAT(e.what(), HasSubstr("calibration")) << k.file;  // the rig file's key
      for (const std::string& s : k.said) EXPECT_THAT(e.what(), HasSubstr(s)) << k.file;
    }
  }
  // The unchanged file is accepted: the checks refuse only what is wrong.
  write_calibration_with(tmp.path() / "good.yml", [](auto&) {});
  {
    Rig rig(load(tmp.path(), "api: images, left: left/%06d.png, right: right/%06d.png, calibration: good.yml"));
    EXPECT_NO_THROW(rig.configure());
  }
  // A calibration for other images than the streams give: refused at configure, not at
  // every frame after.
  write_calibration_with(tmp.path() / "big.yml", [](auto& m) {
    for (const char* k : {"M1", "M2", "P1", "P2"}) m[k] *= 2, m[k].template at<double>(2, 2) = 1;
    m["P1"].template at<double>(2, 3) = 0, m["P2"].template at<double>(2, 3) = 0;
  }, 2 * kW, 2 * kH);
  try {
    Rig rig(load(tmp.path(), "api: images, left: left/%06d.png, right: right/%06d.png, calibration: big.yml"));
    rig.configure();
    ADD_FAILURE() << "accepted a calibration for 320x240 on 160x120 streams";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("calibration"), HasSubstr("big.yml"), HasSubstr("160x120"), HasSubstr("320x240")));
  }
}

TEST(OpenCvCamera, RosCameraInfoThatNoCameraHasIsRefusedNamingTheFileAndTheField) {
  TempDir tmp("opencv_camera_info_checks");
  write_sequences(tmp.path());
  write_camera_info(tmp.path() / "left.yaml", 0.0);
  write_camera_info(tmp.path() / "right.yaml", -148 * 0.07);
  auto edited = [&](const char* name, const std::string& from, const std::string& to) {
    std::ifstream in(tmp.path() / "right.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(tmp.path() / name) << text;
  };
  edited("fx_zero.yaml", "data: [150, 0, 79.5", "data: [0, 0, 79.5");
  edited("fx_negative.yaml", "data: [150, 0, 79.5", "data: [-150, 0, 79.5");
  edited("r_zero.yaml", "data: [1, 0, 0, 0, 1, 0, 0, 0, 1]", "data: [0, 0, 0, 0, 0, 0, 0, 0, 0]");
  edited("p_negative_fx.yaml", "data: [148, 0, 80.5, -10.36", "data: [-148, 0, 80.5, 10.36");
  edited("model.yaml", "plumb_bob", "cubist");
  const std::pair<const char*, std::vector<std::string>> cases[] = {
      {"fx_zero.yaml", {"fx_zero.yaml", "camera_matrix", "fx", "positive"}},
      {"fx_negative.yaml", {"fx_negative.yaml", "camera_matrix", "fx"}},
      {"r_zero.yaml", {"r_zero.yaml", "rectification_matrix", "not a rotation"}},
      {"p_negative_fx.yaml", {"p_negative_fx.yaml", "projection_matrix", "fx"}},
      {"model.yaml", {"model.yaml", "distortion_model", "cubist"}},
  };
  for (const auto& [file, said] : cases) {
    try {
      Rig rig(load(tmp.path(), std::string("api: images, left: left/%06d.png, right: right/%06d.png, "
                                           "calibration: {left: left.yaml, right: ") + file + "}"));
      rig.configure();
      ADD_FAILURE() << "accepted: " << file;
    } catch (const std::exception& e) {
      for (const std::string& s : said) EXPECT_THAT(e.what(), HasSubstr(s)) << file;
    }
  }
}

}  // namespace
}  // namespace eyehand::rig::testing
