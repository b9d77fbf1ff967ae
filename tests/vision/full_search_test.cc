// The full-frame search looks only inside the window where its colour test can pass
// (candidate_window in vision/led_detector.cc). Checked against a plain search of the whole
// frame written here from the rule's definition (blur everything, threshold, label, take
// the largest region, weighted centroid), on random images whose blobs sit right at the
// thresholds, where the blur's rounding decides.
#include "vision/led_detector.h"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

namespace eyehand::vision {
namespace {

// What detect_full returns, by the rule's definition over the whole frame.
LedObservation whole_frame_search(const cv::Mat& image, const LedColorRule& rule, const LedDetectorConfig& config) {
  cv::Mat blurred;  // a new buffer: the image itself must stay as it is
  if (config.blur_kernel_px > 1)
    cv::GaussianBlur(image, blurred, cv::Size(config.blur_kernel_px, config.blur_kernel_px), 0.0, 0.0,
                     cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED);
  else
    blurred = image;
  const int d = rule.channel, a = (d + 1) % 3, b = (d + 2) % 3;
  cv::Mat weight(image.size(), CV_32F), mask(image.size(), CV_8U);
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b px = blurred.at<cv::Vec3b>(r, c);
      const float w = float(px[d]) - float(std::max(px[a], px[b])) - float(rule.min_excess);
      weight.at<float>(r, c) = w;
      mask.at<uchar>(r, c) = w > 0 ? 255 : 0;
    }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<std::tuple<int, int, int, int>> order;  // -area, top, left, label
  for (int k = 1; k < n; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area < config.min_area_px || area > config.max_area_px) continue;
    order.emplace_back(-area, stats.at<int>(k, cv::CC_STAT_TOP), stats.at<int>(k, cv::CC_STAT_LEFT), k);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [area, top, left, k] : order) {
    double sw = 0, sx = 0, sy = 0;
    int peak = 0;
    for (int r = 0; r < image.rows; ++r)
      for (int c = 0; c < image.cols; ++c) {
        if (labels.at<int>(r, c) != k) continue;
        const double w = weight.at<float>(r, c);
        sw += w, sx += w * c, sy += w * r;
        peak = std::max<int>(peak, blurred.at<cv::Vec3b>(r, c)[d]);
      }
    if (peak < rule.min_value) continue;
    LedObservation o;
    o.seen = true;
    o.pixel = {sx / sw, sy / sw};
    o.area_px = -area;
    return o;
  }
  return {};
}

TEST(FullSearch, FindsWhatASearchOfTheWholeFrameFinds) {
  const LedDetectorConfig config;
  const LedDetector detector(config);
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> grey(40, 200), x(0, 159), y(0, 119), radius(1, 6), jitter(-4, 4);
  int seen = 0, cases = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int g = grey(rng);
    cv::Mat image(120, 160, CV_8UC3, cv::Scalar(g, g, g));
    cv::randu(image, cv::Scalar(g - 30, g - 30, g - 30), cv::Scalar(g + 30, g + 30, g + 30));
    // Blobs of either LED's colour, some barely above the excess and the brightness
    // thresholds, some at the image border.
    const int blobs = trial % 5;
    for (int k = 0; k < blobs; ++k) {
      const bool red = (k + trial) % 2 == 0;
      const int excess = k == 0 ? 100 : 78 + jitter(rng), top = std::min(255, 150 + jitter(rng) + (k == 0 ? 60 : 0));
      const int other = std::max(0, top - excess);
      const cv::Scalar colour = red ? cv::Scalar(other, other, top) : cv::Scalar(top, other, other);
      cv::circle(image, {x(rng), y(rng)}, radius(rng), colour, cv::FILLED);
    }
    for (Led led : {Led::kRed, Led::kBlue}) {
      const LedObservation expected = whole_frame_search(image, config.rule(led), config);
      const LedObservation got = detector.detect_full(image, led);
      ++cases;
      ASSERT_EQ(got.seen, expected.seen) << "trial " << trial << " " << to_string(led);
      if (!expected.seen) continue;
      ++seen;
      EXPECT_EQ(got.pixel, expected.pixel) << "trial " << trial << " " << to_string(led);
      EXPECT_EQ(got.area_px, expected.area_px) << "trial " << trial << " " << to_string(led);
    }
  }
  // Both outcomes occur often enough for the comparison to mean something.
  EXPECT_GT(seen, cases / 5);
  EXPECT_LT(seen, cases * 4 / 5);
}

}  // namespace
}  // namespace eyehand::vision
