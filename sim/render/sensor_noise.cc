#include "sim/render/sensor_noise.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace eyehand::render {

SensorNoise::SensorNoise(double stddev, std::uint64_t seed) : stddev_(stddev), rng_(seed) {
  if (stddev_ <= 0.0) return;
  // Box-Muller on the raw 64-bit draws rather than std::normal_distribution, whose
  // algorithm differs between standard libraries: the same seed gives the same image
  // with any compiler.
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  table_.resize(1 << 16);
  for (std::size_t i = 0; i < table_.size(); i += 2) {
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * kScale;  // (0, 1]
    const double u2 = static_cast<double>(rng_() >> 11) * kScale;          // [0, 1)
    const double radius = stddev_ * std::sqrt(-2.0 * std::log(u1));
    table_[i] = static_cast<std::int16_t>(std::clamp(std::round(radius * std::cos(2 * M_PI * u2)), -255.0, 255.0));
    table_[i + 1] = static_cast<std::int16_t>(std::clamp(std::round(radius * std::sin(2 * M_PI * u2)), -255.0, 255.0));
  }
}

void SensorNoise::apply(cv::Mat& bgr) {
  if (stddev_ <= 0.0) return;
  assert(bgr.type() == CV_8UC3);
  for (int r = 0; r < bgr.rows; ++r) {
    std::uint8_t* row = bgr.ptr<std::uint8_t>(r);
    const int n = bgr.cols * 3;
    for (int i = 0; i < n; i += 4) {
      std::uint64_t bits = rng_();  // four 16-bit table indices
      for (int k = 0; k < 4 && i + k < n; ++k, bits >>= 16) {
        const int v = row[i + k] + table_[bits & 0xffff];
        row[i + k] = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
      }
    }
  }
}

}  // namespace eyehand::render
