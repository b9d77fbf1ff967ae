#include "vision/led_detector.h"
#include "model/core/field_check.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace eyehand::vision {
namespace {

void check_image(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC3) {
    throw std::invalid_argument("LedDetector: image must be a non-empty CV_8UC3 (BGR) cv::Mat, got type " +
                                std::to_string(image.type()) + " size " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows));
  }
}

// One qualifying region, in image coordinates.
struct Region {
  Eigen::Vector2d centroid;
  double area_px = 0.0;
  cv::Rect box;
};

// Blurs image(roi) (reading real neighbours outside the window, so the result equals the
// full-frame blur there), thresholds it with `rule` and returns the chosen region: the one
// nearest `prefer` if given, else the largest.
// Working images, kept per thread so that a tick allocates nothing once warmed up (fresh
// full-frame buffers every call cost more in page faults than the filtering itself).
struct Scratch {
  cv::Mat blurred, mask, labels, stats, centroids;
};

//
// The centroid's sums are taken in coordinates whose origin is `sums_at` (image
// coordinates: the full-frame search, whatever window it narrowed to, sums exactly as a
// search of the whole frame does; the window's corner: the local search, as it always has).
// The two differ in the last bits of the centroid only.
enum class SumsAt { kImage, kWindow };
std::optional<Region> find_region(const cv::Mat& image, const cv::Rect& roi, const LedColorRule& rule,
                                  const LedDetectorConfig& config, const std::optional<Eigen::Vector2d>& prefer,
                                  SumsAt sums_at = SumsAt::kWindow) {
  thread_local Scratch scratch;
  // Blur a window grown by the kernel radius, clamped to the image, so that inside `roi`
  // the result is the full-frame blur's (the image border is reflected in both cases).
  const int pad = config.blur_kernel_px / 2;
  const cv::Rect padded = cv::Rect(roi.x - pad, roi.y - pad, roi.width + 2 * pad, roi.height + 2 * pad) &
                          cv::Rect(0, 0, image.cols, image.rows);
  cv::Mat blurred_padded;
  if (config.blur_kernel_px > 1) {
    cv::GaussianBlur(image(padded), scratch.blurred, cv::Size(config.blur_kernel_px, config.blur_kernel_px), 0.0,
                     0.0, cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED);
    blurred_padded = scratch.blurred;
  } else {
    blurred_padded = image(padded);
  }
  const cv::Mat blurred = blurred_padded(roi - padded.tl());
  const int dominant = rule.channel;
  const int other_a = (dominant + 1) % 3;
  const int other_b = (dominant + 2) % 3;
  const float min_excess = static_cast<float>(rule.min_excess);

  // Membership and weight use the chromatic excess only, which over a grey background is
  // linear in the LED's coverage of the pixel whatever the grey level: the rim then
  // weighs the same on a bright and a dark background and the centroid stays unbiased.
  const auto weight_of = [&](const uchar* px) {
    return static_cast<float>(px[dominant]) - static_cast<float>(std::max(px[other_a], px[other_b])) - min_excess;
  };
  cv::Mat& mask = scratch.mask;
  mask.create(roi.size(), CV_8U);
  for (int r = 0; r < roi.height; ++r) {
    const uchar* px = blurred.ptr<uchar>(r);
    uchar* m = mask.ptr<uchar>(r);
    for (int c = 0; c < roi.width; ++c, px += 3) m[c] = weight_of(px) > 0.0f ? 255 : 0;
  }

  cv::Mat& labels = scratch.labels;
  cv::Mat& stats = scratch.stats;
  cv::Mat& centroids = scratch.centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  // Candidates by preference: nearest to `prefer`, or largest; ties go to the region that
  // starts higher, then further left, in image coordinates, so that the choice does not
  // depend on the window searched (label numbers do).
  std::vector<std::tuple<double, int, int, int>> candidates;
  for (int k = 1; k < count; ++k) {
    const double area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area < config.min_area_px || area > config.max_area_px) continue;
    double score = area;
    if (prefer) {
      const double dx = centroids.at<double>(k, 0) + roi.x - prefer->x();
      const double dy = centroids.at<double>(k, 1) + roi.y - prefer->y();
      score = -(dx * dx + dy * dy);
    }
    candidates.emplace_back(-score, stats.at<int>(k, cv::CC_STAT_TOP) + roi.y, stats.at<int>(k, cv::CC_STAT_LEFT) + roi.x, k);
  }
  std::sort(candidates.begin(), candidates.end());

  const uchar min_value = cv::saturate_cast<uchar>(std::ceil(rule.min_value));
  const int ox = sums_at == SumsAt::kImage ? roi.x : 0, oy = sums_at == SumsAt::kImage ? roi.y : 0;
  for (const auto& [score, top, left, k] : candidates) {
    const cv::Rect box(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                       stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
    double sum_w = 0.0, sum_wx = 0.0, sum_wy = 0.0;
    uchar peak = 0;
    for (int r = box.y; r < box.y + box.height; ++r) {
      const int* lab = labels.ptr<int>(r);
      const uchar* row = blurred.ptr<uchar>(r);
      for (int c = box.x; c < box.x + box.width; ++c) {
        if (lab[c] != k) continue;
        const uchar* px = row + 3 * c;
        const double w = weight_of(px);
        peak = std::max(peak, px[dominant]);
        sum_w += w;
        sum_wx += w * (c + ox);
        sum_wy += w * (r + oy);
      }
    }
    if (peak < min_value) continue;  // coloured but not bright: a lit object, not an LED
    assert(sum_w > 0.0);
    Region region;
    region.centroid = {sum_wx / sum_w + (roi.x - ox), sum_wy / sum_w + (roi.y - oy)};
    region.area_px = stats.at<int>(k, cv::CC_STAT_AREA);
    region.box = box + roi.tl();
    return region;
  }
  return std::nullopt;
}

// The smallest window outside which no pixel can pass find_region's colour test, so that a
// search there finds what a search of the whole frame finds. A blurred pixel passes only if
// (dominant - other) exceeds min_excess for both other channels, and a blurred difference
// is a weighted mean of the raw differences within the kernel's radius (up to a unit of
// rounding): so some raw pixel within that radius has dominant - other_a above
// min_excess - 2, and one has dominant - other_b above it. The window is the intersection of
// the two bounding boxes of those raw pixels, each grown by the radius. Empty when there is
// no such pixel: a full-frame search of an image without the LED costs one pass.
cv::Rect candidate_window(const cv::Mat& image, const LedColorRule& rule, int radius) {
  const int dominant = rule.channel, other_a = (dominant + 1) % 3, other_b = (dominant + 2) % 3;
  const int threshold = static_cast<int>(std::floor(rule.min_excess)) - 2;
  int a_x0 = image.cols, a_x1 = -1, a_y0 = image.rows, a_y1 = -1;
  int b_x0 = image.cols, b_x1 = -1, b_y0 = image.rows, b_y1 = -1;
  for (int r = 0; r < image.rows; ++r) {
    const uchar* px = image.ptr<uchar>(r);
    int row_a0 = image.cols, row_a1 = -1, row_b0 = image.cols, row_b1 = -1;
    for (int c = 0; c < image.cols; ++c, px += 3) {
      const int d = px[dominant];
      if (d - px[other_a] > threshold) {
        row_a0 = std::min(row_a0, c);
        row_a1 = c;
      }
      if (d - px[other_b] > threshold) {
        row_b0 = std::min(row_b0, c);
        row_b1 = c;
      }
    }
    if (row_a1 >= 0) {
      a_x0 = std::min(a_x0, row_a0), a_x1 = std::max(a_x1, row_a1), a_y0 = std::min(a_y0, r), a_y1 = r;
    }
    if (row_b1 >= 0) {
      b_x0 = std::min(b_x0, row_b0), b_x1 = std::max(b_x1, row_b1), b_y0 = std::min(b_y0, r), b_y1 = r;
    }
  }
  if (a_x1 < 0 || b_x1 < 0) return {};
  const auto grown = [&](int x0, int x1, int y0, int y1) {
    return cv::Rect(x0 - radius, y0 - radius, x1 - x0 + 1 + 2 * radius, y1 - y0 + 1 + 2 * radius);
  };
  return grown(a_x0, a_x1, a_y0, a_y1) & grown(b_x0, b_x1, b_y0, b_y1) & cv::Rect(0, 0, image.cols, image.rows);
}

// True when the region touches an edge of the window that is not an edge of the image:
// part of it may lie outside the window.
bool cut_by_window(const cv::Rect& box, const cv::Rect& roi, const cv::Size& image) {
  return (box.x == roi.x && roi.x > 0) || (box.y == roi.y && roi.y > 0) ||
         (box.br().x == roi.br().x && roi.br().x < image.width) ||
         (box.br().y == roi.br().y && roi.br().y < image.height);
}

LedObservation to_observation(const Region& region, bool local) {
  LedObservation observation;
  observation.seen = true;
  observation.pixel = region.centroid;
  observation.area_px = region.area_px;
  observation.box = region.box;
  observation.local_search_used = local;
  return observation;
}

}  // namespace

const char* to_string(Led led) { return led == Led::kRed ? "red" : "blue"; }

void LedColorRule::validate(const char* name) const {
  const FieldCheck require("");
  const std::string prefix = std::string("LedDetectorConfig.") + name + ".";
  require(channel >= 0 && channel <= 2, prefix + "channel", channel, "must be 0 (B), 1 (G) or 2 (R)");
  require(std::isfinite(min_value) && min_value >= 0.0 && min_value <= 255.0, prefix + "min_value", min_value,
          "must be in [0, 255]");
  require(std::isfinite(min_excess) && min_excess >= 1.0 && min_excess <= 255.0, prefix + "min_excess",
          min_excess, "must be in [1, 255]");
}

void LedDetectorConfig::validate() const {
  const FieldCheck require("");
  red.validate("red");
  blue.validate("blue");
  require(red.channel != blue.channel, "LedDetectorConfig.blue.channel", blue.channel,
          "must differ from red.channel, or the LEDs cannot be told apart");
  require(blur_kernel_px >= 1 && blur_kernel_px % 2 == 1 && blur_kernel_px <= 31, "LedDetectorConfig.blur_kernel_px",
          blur_kernel_px, "must be odd, in [1, 31]");
  require(std::isfinite(min_area_px) && min_area_px >= 1.0, "LedDetectorConfig.min_area_px", min_area_px,
          "must be at least 1 px");
  require(std::isfinite(max_area_px) && max_area_px >= min_area_px, "LedDetectorConfig.max_area_px", max_area_px,
          "must be at least min_area_px");
  require(search_half_size_px >= 2, "LedDetectorConfig.search_half_size_px", search_half_size_px,
          "must be at least 2 px");
}

LedDetector::LedDetector(const LedDetectorConfig& config) : config_(config) { config_.validate(); }

LedObservation LedDetector::detect(const cv::Mat& image, Led led,
                                   const std::optional<Eigen::Vector2d>& previous) const {
  if (previous && previous->allFinite()) {
    LedObservation local = detect_local(image, led, *previous);
    if (local.seen) return local;
  }
  return detect_full(image, led);
}

namespace {

// The search window around `around` (px), clamped to the image: empty when outside.
cv::Rect local_window(const Eigen::Vector2d& around, int h, const cv::Size& size) {
  // Clamp before converting so that far-off positions cannot overflow int.
  const double u = std::clamp(std::round(around.x()), -2.0 * h, size.width + 2.0 * h);
  const double v = std::clamp(std::round(around.y()), -2.0 * h, size.height + 2.0 * h);
  return cv::Rect(static_cast<int>(u) - h, static_cast<int>(v) - h, 2 * h + 1, 2 * h + 1) & cv::Rect(cv::Point(), size);
}

// What find_region reads for a window: the blur's padding, and the padding's own
// border, which OpenCV takes from the image around a sub-image.
cv::Rect reach_of(const cv::Rect& window, int blur_kernel_px, const cv::Size& size) {
  const int pad = 2 * (blur_kernel_px / 2) + 1;
  return cv::Rect(window.x - pad, window.y - pad, window.width + 2 * pad, window.height + 2 * pad) & cv::Rect(cv::Point(), size);
}

}  // namespace

cv::Rect LedDetector::local_reach(const Eigen::Vector2d& around, const cv::Size& size) const {
  if (!around.allFinite()) return {};
  return reach_of(local_window(around, config_.search_half_size_px, size), config_.blur_kernel_px, size);
}

LedObservation LedDetector::detect_local(const cv::Mat& image, Led led, const Eigen::Vector2d& around) const {
  check_image(image);
  if (!around.allFinite()) return {};
  const cv::Rect frame(0, 0, image.cols, image.rows);
  const int h = config_.search_half_size_px;
  cv::Rect roi = local_window(around, h, image.size());
  if (roi.empty()) return {};
  const LedColorRule& rule = config_.rule(led);
  std::optional<Region> region = find_region(image, roi, rule, config_, around);
  // A region cut by the window: grow the window around it (twice), then give up locally.
  for (int attempt = 0; region && cut_by_window(region->box, roi, image.size()); ++attempt) {
    if (attempt == 2) return detect_full(image, led);
    const cv::Rect grown(region->box.x - h, region->box.y - h, region->box.width + 2 * h,
                         region->box.height + 2 * h);
    roi = grown & frame;
    region = find_region(image, roi, rule, config_, region->centroid);
  }
  LedObservation observation = region ? to_observation(*region, true) : LedObservation{};
  observation.pixels_read = reach_of(roi, config_.blur_kernel_px, image.size());
  return observation;
}

LedObservation LedDetector::detect_full(const cv::Mat& image, Led led) const {
  check_image(image);
  LedObservation observation;
  observation.pixels_read = cv::Rect(0, 0, image.cols, image.rows);
  const cv::Rect roi = candidate_window(image, config_.rule(led), config_.blur_kernel_px / 2);
  if (roi.empty()) return observation;  // nothing of the LED's colour anywhere: the usual case for a hidden LED
  const std::optional<Region> region = find_region(image, roi, config_.rule(led), config_, std::nullopt, SumsAt::kImage);
  if (!region) return observation;
  observation = to_observation(*region, false);
  observation.pixels_read = cv::Rect(0, 0, image.cols, image.rows);
  return observation;
}

LedTracker::LedTracker(const LedDetectorConfig& config) : detector_(config) {}

LedObservation LedTracker::update(const cv::Mat& image, Eye eye, Led led) {
  std::optional<Eigen::Vector2d>& last = last_[static_cast<int>(eye)][static_cast<int>(led)];
  const LedObservation observation = detector_.detect(image, led, last);
  last = observation.seen ? std::optional<Eigen::Vector2d>(observation.pixel) : std::nullopt;
  return observation;
}

StereoLedObservation LedTracker::update(const cv::Mat& left, const cv::Mat& right, Led led) {
  StereoLedObservation observation;
  observation.left = update(left, Eye::kLeft, led);
  observation.right = update(right, Eye::kRight, led);
  return observation;
}

std::optional<Eigen::Vector2d> LedTracker::last_position(Eye eye, Led led) const {
  return last_[static_cast<int>(eye)][static_cast<int>(led)];
}

void LedTracker::reset() {
  for (auto& eye : last_) eye.fill(std::nullopt);
}

void LedTracker::forget(Eye eye, Led led) { last_[static_cast<int>(eye)][static_cast<int>(led)].reset(); }

}  // namespace eyehand::vision
