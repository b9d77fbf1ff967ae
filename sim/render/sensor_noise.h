// Seeded Gaussian sensor noise for 8-bit images.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <random>

namespace eyehand::render {

class SensorNoise {
 public:
  // stddev in intensity levels (0..255 scale); 0 makes apply() a no-op.
  SensorNoise(double stddev, std::uint64_t seed) : stddev_(stddev), rng_(seed) {}

  // Adds rounded N(0, stddev^2) to every channel of a CV_8UC3 image, saturating at
  // 0 and 255. Each call continues the generator's sequence (a new noise frame).
  void apply(cv::Mat& bgr);

 private:
  double stddev_;
  std::mt19937_64 rng_;
};

}  // namespace eyehand::render
