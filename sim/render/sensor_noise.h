// Seeded Gaussian sensor noise for 8-bit images.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include <cstdint>

namespace eyehand::render {

class SensorNoise {
 public:
  // stddev in intensity levels (0..255 scale); 0 makes apply() a no-op.
  SensorNoise(double stddev, std::uint64_t seed);

  // Adds rounded N(0, stddev^2) to every channel of a CV_8UC3 image, saturating at 0 and
  // 255. The noise of a pixel is a function of (seed, exposure, stream, its place in the
  // image) alone, as a counter-based generator draws it: `bgr` may be a part of the image
  // whose top-left pixel is `origin`, and it gets exactly the noise the whole image has
  // there. So a region read out alone costs only its own pixels, and the same exposure
  // drawn again gets the same noise. Per-pixel Box-Muller costs ~50 ms a stereo pair at
  // 640x480; the deviates are drawn once into a table of 2^16 and each channel picks one
  // with 16 bits of the pixel's hash.
  void apply(cv::Mat& bgr, std::uint64_t exposure, std::uint32_t stream, cv::Point origin = {}) const;

 private:
  double stddev_;
  std::uint64_t key_ = 0;            // the seed, mixed: keys every exposure and stream
  std::vector<std::int16_t> table_;  // rounded N(0, stddev^2) deviates, clamped to +-255
};

}  // namespace eyehand::render
