#include "vision/overlay.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace eyehand::vision {
namespace {

constexpr int kShift = 4;  // sub-pixel drawing: coordinates in 1/16 px
constexpr double kScale = 1 << kShift;

cv::Point fixed_point(double u, double v) {
  return {static_cast<int>(std::lround(u * kScale)), static_cast<int>(std::lround(v * kScale))};
}

void check(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC3) {
    throw std::invalid_argument("draw_observation: image must be a non-empty CV_8UC3 cv::Mat");
  }
}

}  // namespace

void draw_observation(cv::Mat& image, const LedObservation& observation, Led led) {
  check(image);
  // Yellow around red, green around blue: both stay visible on the LED and the scene.
  const cv::Scalar colour = led == Led::kRed ? cv::Scalar(0, 255, 255) : cv::Scalar(0, 255, 0);
  if (!observation.seen) {
    const int line = 16 + 18 * static_cast<int>(led);
    cv::putText(image, std::string(to_string(led)) + " not seen", {8, line}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                colour, 1, cv::LINE_AA);
    return;
  }
  const double u = observation.pixel.x(), v = observation.pixel.y();
  const double radius = std::sqrt(observation.area_px / std::numbers::pi) + 3.0;
  cv::circle(image, fixed_point(u, v), static_cast<int>(radius * kScale), colour, 1, cv::LINE_AA, kShift);
  cv::line(image, fixed_point(u - radius - 4, v), fixed_point(u - radius + 2, v), colour, 1, cv::LINE_AA, kShift);
  cv::line(image, fixed_point(u + radius - 2, v), fixed_point(u + radius + 4, v), colour, 1, cv::LINE_AA, kShift);
  cv::line(image, fixed_point(u, v - radius - 4), fixed_point(u, v - radius + 2), colour, 1, cv::LINE_AA, kShift);
  cv::line(image, fixed_point(u, v + radius - 2), fixed_point(u, v + radius + 4), colour, 1, cv::LINE_AA, kShift);
}

void draw_image_centre(cv::Mat& image, double cx, double cy) {
  check(image);
  const cv::Scalar white(255, 255, 255);
  cv::line(image, fixed_point(cx - 6, cy), fixed_point(cx + 6, cy), white, 1, cv::LINE_AA, kShift);
  cv::line(image, fixed_point(cx, cy - 6), fixed_point(cx, cy + 6), white, 1, cv::LINE_AA, kShift);
}

}  // namespace eyehand::vision
