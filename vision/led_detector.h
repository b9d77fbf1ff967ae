// LED detection as in the paper (section III): 5x5 Gaussian low-pass, a colour threshold
// per LED, the sub-pixel centroid of the bright region, searched in a local window around
// the last position first and over the full frame when the LED is lost.
//
// Images are cv::Mat CV_8UC3 in BGR order. Pixel convention: the centre of the top-left
// pixel is (0, 0), u right, v down.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <limits>
#include <optional>

namespace eyehand::vision {

// The two LEDs of the rig, told apart by colour: red on the hand, blue on the target.
enum class Led { kRed = 0, kBlue = 1 };
inline constexpr int kLedCount = 2;
const char* to_string(Led led);

// A chromaticity rule for a saturated emissive LED, applied to the blurred image: a pixel
// belongs to the LED when its dominant channel exceeds the larger of the two other
// channels by more than `min_excess`, and a connected region is an LED only if its
// brightest pixel's dominant channel reaches `min_value` (lit coloured objects do not).
// A pixel's weight in the centroid is (dominant - other - min_excess): over a grey
// background it is linear in the LED's coverage of the pixel whatever the grey level,
// and it falls continuously to zero at the rim, so the centroid does not jump with the
// rim's pixelisation. Purple pixels where a red and a blue blob touch fail both rules.
struct LedColorRule {
  int channel = 2;           // dominant channel index in BGR: 0 blue, 1 green, 2 red
  double min_value = 150.0;  // 0..255
  double min_excess = 80.0;  // 1..255

  // Throws std::invalid_argument naming `name`.field and the value.
  void validate(const char* name) const;
};

struct LedDetectorConfig {
  LedColorRule red{2, 150.0, 80.0};
  LedColorRule blue{0, 150.0, 80.0};
  int blur_kernel_px = 5;          // Gaussian low-pass window (odd, px); 1 disables it
  double min_area_px = 3.0;        // smaller thresholded regions are noise or occluded LEDs
  double max_area_px = 5000.0;     // larger regions are not an LED (a red object, a lamp)
  int search_half_size_px = 48;    // local window: last position +- this (px)

  // Throws std::invalid_argument naming the bad field and value.
  void validate() const;
  const LedColorRule& rule(Led led) const { return led == Led::kRed ? red : blue; }
};

struct LedObservation {
  bool seen = false;  // false: not found; `pixel` is then NaN, never a stale position
  Eigen::Vector2d pixel = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());  // (u, v) px
  double area_px = 0.0;            // pixel count of the thresholded region (px^2)
  cv::Rect box;                    // the region's bounding box in the image (px)
  bool local_search_used = false;  // true when found by the local window search
  // The pixels the result depends on: the search window grown by the blur's reach, or
  // the whole image after a full-frame search. Other pixels elsewhere give the same result.
  cv::Rect pixels_read;
};

// Stateless detector: const, safe to share between threads.
class LedDetector {
 public:
  // Throws std::invalid_argument (from config.validate()).
  explicit LedDetector(const LedDetectorConfig& config = {});

  // Local window search around `previous` when given (finite), then a full-frame search
  // if the LED was not found there. Throws std::invalid_argument unless the image is a
  // non-empty CV_8UC3.
  LedObservation detect(const cv::Mat& image, Led led,
                        const std::optional<Eigen::Vector2d>& previous = std::nullopt) const;

  // Only the window of half size search_half_size_px around `around` (px); picks the
  // region nearest to `around`. Only the window is blurred and thresholded. A region cut
  // by the window's edge is re-measured in a window grown around it, so the centroid is
  // the same as a full search's. Not seen when nothing qualifies there. Same throws.
  LedObservation detect_local(const cv::Mat& image, Led led, const Eigen::Vector2d& around) const;

  // The whole frame; picks the largest qualifying region. Same throws.
  LedObservation detect_full(const cv::Mat& image, Led led) const;

  // The pixels detect_local(around) reads in an image of `size` when the region it finds
  // is not cut by its window (else it reads more): what a camera's region of interest
  // must hold for the local search.
  cv::Rect local_reach(const Eigen::Vector2d& around, const cv::Size& size) const;

  const LedDetectorConfig& config() const { return config_; }

 private:
  LedDetectorConfig config_;
};

enum class Eye { kLeft = 0, kRight = 1 };

struct StereoLedObservation {
  LedObservation left;
  LedObservation right;
  bool seen_by_both() const { return left.seen && right.seen; }
};

// Keeps the last position of each LED in each eye and searches locally around it; an LED
// that is not seen is forgotten, so the next frame searches the full frame again.
class LedTracker {
 public:
  // Throws std::invalid_argument (from config.validate()).
  explicit LedTracker(const LedDetectorConfig& config = {});

  // Detects `led` in one eye's image and updates that eye's memory. Throws as
  // LedDetector::detect.
  LedObservation update(const cv::Mat& image, Eye eye, Led led);
  // Both eyes for one LED.
  StereoLedObservation update(const cv::Mat& left, const cv::Mat& right, Led led);

  // Last seen position (px), none when lost or never seen.
  std::optional<Eigen::Vector2d> last_position(Eye eye, Led led) const;
  void reset();  // forget everything (for instance after a large head move)
  void forget(Eye eye, Led led);

  const LedDetector& detector() const { return detector_; }

 private:
  LedDetector detector_;
  std::array<std::array<std::optional<Eigen::Vector2d>, kLedCount>, 2> last_{};
};

}  // namespace eyehand::vision
