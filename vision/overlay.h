// Drawing detections onto frames, for tracking videos and reports.
#pragma once

#include "vision/led_detector.h"

#include <opencv2/core.hpp>

namespace eyehand::vision {

// Draws a cross and a circle (radius from the region's area) at a seen LED, in a colour
// that contrasts with the LED's own, and a small "<colour> not seen" label in the top-left
// corner otherwise (one line per LED). Throws std::invalid_argument unless the image is a
// non-empty CV_8UC3.
void draw_observation(cv::Mat& image, const LedObservation& observation, Led led);

// Draws a small cross at the image centre (cx, cy) in px, the fixation reference.
void draw_image_centre(cv::Mat& image, double cx, double cy);

}  // namespace eyehand::vision
