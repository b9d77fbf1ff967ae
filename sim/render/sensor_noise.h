// Seeded Gaussian sensor noise for 8-bit images.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include <cstdint>
#include <random>

namespace eyehand::render {

class SensorNoise {
 public:
  // stddev in intensity levels (0..255 scale); 0 makes apply() a no-op.
  SensorNoise(double stddev, std::uint64_t seed);

  // Adds rounded N(0, stddev^2) to every channel of a CV_8UC3 image, saturating at
  // 0 and 255. Each call continues the generator's sequence (a new noise frame).
  // Per-pixel Box-Muller costs ~50 ms a stereo pair at 640x480; the deviates are drawn
  // once into a table of 2^16 and every pixel picks one with 16 random bits, which keeps
  // a noisy tick as cheap as a clean one.
  void apply(cv::Mat& bgr);

 private:
  double stddev_;
  std::mt19937_64 rng_;
  std::vector<std::int16_t> table_;  // rounded N(0, stddev^2) deviates, clamped to +-255
};

}  // namespace eyehand::render
