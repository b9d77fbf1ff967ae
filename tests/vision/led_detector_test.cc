// LED detection on synthetic frames whose LED disks have exactly known sub-pixel centres.
#include "vision/led_detector.h"

#include "tests/vision/synthetic_scene.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace eyehand::vision {
namespace {

using testing::Disk;
using testing::frame_with;
using testing::kBlueLed;
using testing::kRedLed;

double distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm(); }

TEST(LedDetectorConfig, DefaultsAreValid) { EXPECT_NO_THROW(LedDetectorConfig{}.validate()); }

TEST(LedDetectorConfig, BadFieldsAreNamed) {
  auto message = [](LedDetectorConfig c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  LedDetectorConfig c;
  c.blur_kernel_px = 4;
  EXPECT_NE(message(c).find("blur_kernel_px"), std::string::npos) << message(c);
  c = {};
  c.red.channel = 3;
  EXPECT_NE(message(c).find("red.channel"), std::string::npos) << message(c);
  c = {};
  c.blue.channel = 2;  // same as red: indistinguishable
  EXPECT_NE(message(c).find("blue.channel"), std::string::npos) << message(c);
  c = {};
  c.max_area_px = 1.0;
  EXPECT_NE(message(c).find("max_area_px"), std::string::npos) << message(c);
  c = {};
  c.search_half_size_px = 0;
  EXPECT_NE(message(c).find("search_half_size_px"), std::string::npos) << message(c);
  EXPECT_THROW(LedDetector{c}, std::invalid_argument);
}

TEST(LedDetector, RejectsWrongImageType) {
  const LedDetector detector;
  EXPECT_THROW(detector.detect_full(cv::Mat(), Led::kRed), std::invalid_argument);
  EXPECT_THROW(detector.detect_full(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), Led::kRed), std::invalid_argument);
  EXPECT_THROW(detector.detect_local(cv::Mat(480, 640, CV_32FC3), Led::kBlue, {10, 10}), std::invalid_argument);
}

TEST(LedDetector, SceneWithoutLedsShowsNone) {
  const LedDetector detector;
  const cv::Mat image = frame_with({}, 1);
  for (Led led : {Led::kRed, Led::kBlue}) {
    const LedObservation o = detector.detect_full(image, led);
    EXPECT_FALSE(o.seen) << to_string(led) << " at " << o.pixel.transpose();
    EXPECT_TRUE(o.pixel.array().isNaN().all());
  }
}

TEST(LedDetector, SubPixelCentroidOfBothColours) {
  const LedDetector detector;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(30.0, 610.0), v(150.0, 450.0), radius(2.5, 10.0);
  double worst = 0.0;
  for (int i = 0; i < 40; ++i) {
    const Disk red{{u(rng), v(rng)}, radius(rng), kRedLed};
    Disk blue{{u(rng), v(rng)}, radius(rng), kBlueLed};
    if (distance(red.centre, blue.centre) < red.radius_px + blue.radius_px + 4) continue;
    const cv::Mat image = frame_with({red, blue}, 100 + i);
    const LedObservation r = detector.detect_full(image, Led::kRed);
    const LedObservation b = detector.detect_full(image, Led::kBlue);
    ASSERT_TRUE(r.seen && b.seen) << "frame " << i;
    EXPECT_LT(distance(r.pixel, red.centre), 0.1) << "red r=" << red.radius_px << " at " << red.centre.transpose();
    EXPECT_LT(distance(b.pixel, blue.centre), 0.1) << "blue r=" << blue.radius_px << " at " << blue.centre.transpose();
    EXPECT_FALSE(r.local_search_used);
    worst = std::max({worst, distance(r.pixel, red.centre), distance(b.pixel, blue.centre)});
  }
  RecordProperty("worst_centroid_error_px", std::to_string(worst));
}

TEST(LedDetector, LocalAndFullSearchAgree) {
  const LedDetector detector;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(60.0, 580.0), v(60.0, 420.0), offset(-30.0, 30.0);
  for (int i = 0; i < 20; ++i) {
    const Disk red{{u(rng), v(rng)}, 6.0, kRedLed};
    const cv::Mat image = frame_with({red}, 200 + i);
    const LedObservation full = detector.detect_full(image, Led::kRed);
    const Eigen::Vector2d previous = red.centre + Eigen::Vector2d(offset(rng), offset(rng));
    const LedObservation local = detector.detect_local(image, Led::kRed, previous);
    ASSERT_TRUE(full.seen && local.seen);
    EXPECT_TRUE(local.local_search_used);
    EXPECT_NEAR(distance(local.pixel, full.pixel), 0.0, 1e-9);
    EXPECT_EQ(local.area_px, full.area_px);
  }
}

TEST(LedDetector, RegionCutByTheWindowIsMeasuredWhole) {
  const LedDetector detector;
  const Disk red{{300.3, 200.7}, 9.0, kRedLed};
  const cv::Mat image = frame_with({red}, 3);
  const LedObservation full = detector.detect_full(image, Led::kRed);
  // The window ends inside the disk.
  const double h = detector.config().search_half_size_px;
  const LedObservation local = detector.detect_local(image, Led::kRed, red.centre + Eigen::Vector2d(h + 3, 0));
  ASSERT_TRUE(local.seen);
  EXPECT_TRUE(local.local_search_used);
  EXPECT_NEAR(distance(local.pixel, full.pixel), 0.0, 1e-9);
}

TEST(LedDetector, LocalSearchFindsNothingFarAway) {
  const LedDetector detector;
  const cv::Mat image = frame_with({Disk{{100, 300}, 5, kRedLed}}, 4);
  EXPECT_FALSE(detector.detect_local(image, Led::kRed, {400, 300}).seen);
  EXPECT_FALSE(detector.detect_local(image, Led::kRed, {-1e9, 1e9}).seen);
  // detect() falls back to the full frame.
  const LedObservation o = detector.detect(image, Led::kRed, Eigen::Vector2d(400, 300));
  ASSERT_TRUE(o.seen);
  EXPECT_FALSE(o.local_search_used);
  EXPECT_LT(distance(o.pixel, {100, 300}), 0.1);
}

TEST(LedTracker, LostOutOfFrameThenFoundAgain) {
  LedTracker tracker;
  const Disk start{{320.4, 240.2}, 5.0, kRedLed};
  LedObservation o = tracker.update(frame_with({start}, 10), Eye::kLeft, Led::kRed);
  ASSERT_TRUE(o.seen);
  EXPECT_FALSE(o.local_search_used);  // nothing known yet: full search
  o = tracker.update(frame_with({Disk{{330.1, 236.6}, 5.0, kRedLed}}, 11), Eye::kLeft, Led::kRed);
  ASSERT_TRUE(o.seen);
  EXPECT_TRUE(o.local_search_used);
  EXPECT_LT(distance(o.pixel, {330.1, 236.6}), 0.1);

  // Out of the frame: explicitly not seen, nothing stale remembered.
  o = tracker.update(frame_with({Disk{{-40.0, 236.6}, 5.0, kRedLed}}, 12), Eye::kLeft, Led::kRed);
  EXPECT_FALSE(o.seen);
  EXPECT_TRUE(o.pixel.array().isNaN().all());
  EXPECT_FALSE(tracker.last_position(Eye::kLeft, Led::kRed).has_value());

  // Back, far from where it was lost: the full search finds it, then local tracking resumes.
  const Disk back{{550.7, 90.3}, 5.0, kRedLed};
  o = tracker.update(frame_with({back}, 13), Eye::kLeft, Led::kRed);
  ASSERT_TRUE(o.seen);
  EXPECT_FALSE(o.local_search_used);
  EXPECT_LT(distance(o.pixel, back.centre), 0.1);
  o = tracker.update(frame_with({back}, 14), Eye::kLeft, Led::kRed);
  EXPECT_TRUE(o.seen && o.local_search_used);
  // The other eye and LED were never touched.
  EXPECT_FALSE(tracker.last_position(Eye::kRight, Led::kRed).has_value());
  EXPECT_FALSE(tracker.last_position(Eye::kLeft, Led::kBlue).has_value());
}

// The image border is reflected by the low-pass filter, so a cut LED is measured a little
// less precisely than one in the open (0.5 px here).
TEST(LedDetector, LedHalfOutsideTheImageGivesVisiblePart) {
  const LedDetector detector;
  const Disk blue{{1.2, 300.4}, 6.0, kBlueLed};
  const Eigen::Vector2d expected = testing::visible_centroid(blue, cv::Rect(0, 0, 640, 480));
  const LedObservation o = detector.detect_full(frame_with({blue}, 6), Led::kBlue);
  ASSERT_TRUE(o.seen);
  EXPECT_LT(distance(o.pixel, expected), 0.5) << o.pixel.transpose() << " want " << expected.transpose();
}

// Documented behaviour: a partly hidden LED is reported at the centroid of its visible
// part (so a tracker keeps it), or not seen once that part is below min_area_px.
TEST(LedDetector, PartlyOccludedLedGivesVisiblePartOrNotSeen) {
  const LedDetector detector;
  const Disk red{{320.3, 240.6}, 7.0, kRedLed};
  double last_area = detector.detect_full(testing::frame_with({red}, 1), Led::kRed).area_px;
  for (int bar_right : {318, 321, 324}) {  // grey bar covers columns [250, bar_right)
    const cv::Rect bar(250, 200, bar_right - 250, 80);
    cv::Mat image = testing::make_background();
    testing::draw_disk(image, red);
    cv::rectangle(image, bar, cv::Scalar(140, 140, 140), cv::FILLED);
    image = testing::finish(image, bar_right);
    double visible_area = 0.0;
    const cv::Rect visible(bar_right, 0, 640 - bar_right, 480);
    const Eigen::Vector2d expected = testing::visible_centroid(red, visible, &visible_area);
    const LedObservation o = detector.detect_full(image, Led::kRed);
    ASSERT_TRUE(o.seen) << "bar to " << bar_right;
    EXPECT_LT(distance(o.pixel, expected), 0.35) << "bar to " << bar_right << " got " << o.pixel.transpose()
                                                 << " want " << expected.transpose();
    // The thresholded area shrinks with the visible part.
    EXPECT_LT(o.area_px, last_area);
    last_area = o.area_px;
  }
  // Only a sliver left: below the minimum area, not seen.
  LedDetectorConfig config;
  config.min_area_px = 12.0;
  const LedDetector strict(config);
  cv::Mat image = testing::make_background();
  testing::draw_disk(image, red);
  cv::rectangle(image, cv::Rect(250, 200, 327 - 250, 80), cv::Scalar(140, 140, 140), cv::FILLED);
  image = testing::finish(image, 5);
  EXPECT_FALSE(strict.detect_full(image, Led::kRed).seen);
}

TEST(LedDetector, TouchingRedAndBlueAreToldApart) {
  const LedDetector detector;
  for (double gap : {0.0, 1.0, 3.0}) {
    const Disk red{{300.2, 150.4}, 5.0, kRedLed};
    const Disk blue{{300.2 + 10.0 + gap, 150.4 + 0.3}, 5.0, kBlueLed};
    const cv::Mat image = frame_with({red, blue}, 20 + static_cast<int>(gap));
    const LedObservation r = detector.detect_full(image, Led::kRed);
    const LedObservation b = detector.detect_full(image, Led::kBlue);
    ASSERT_TRUE(r.seen && b.seen) << "gap " << gap;
    // Each within a small fraction of its radius of its own centre: the colours do not merge.
    const double tolerance = gap >= 3.0 ? 0.1 : 0.3;
    EXPECT_LT(distance(r.pixel, red.centre), tolerance) << "gap " << gap << " red " << r.pixel.transpose();
    EXPECT_LT(distance(b.pixel, blue.centre), tolerance) << "gap " << gap << " blue " << b.pixel.transpose();
    // Local search around one LED never returns the other.
    const LedObservation rl = detector.detect_local(image, Led::kRed, blue.centre);
    ASSERT_TRUE(rl.seen);
    EXPECT_LT(distance(rl.pixel, red.centre), tolerance);
  }
}

TEST(LedDetector, LocalSearchPrefersTheRegionNearestThePreviousPosition) {
  const LedDetector detector;
  const Disk big{{300, 240}, 8.0, kRedLed};
  const Disk small{{330.5, 240.5}, 4.0, kRedLed};  // a reflection, say
  const cv::Mat image = frame_with({big, small}, 30);
  EXPECT_LT(distance(detector.detect_full(image, Led::kRed).pixel, big.centre), 0.1);  // largest
  const LedObservation near_small = detector.detect_local(image, Led::kRed, {333, 241});
  ASSERT_TRUE(near_small.seen);
  EXPECT_LT(distance(near_small.pixel, small.centre), 0.1);
}

TEST(LedDetector, RegionsOutsideTheAreaRangeAreNotLeds) {
  LedDetectorConfig config;
  config.max_area_px = 200.0;
  const LedDetector detector(config);
  const cv::Mat image = frame_with({Disk{{320, 240}, 20.0, kRedLed}}, 31);  // ~1250 px
  EXPECT_FALSE(detector.detect_full(image, Led::kRed).seen);
}

}  // namespace
}  // namespace eyehand::vision
