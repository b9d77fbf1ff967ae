#include "sim/render/sensor_noise.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace eyehand::render {

void SensorNoise::apply(cv::Mat& bgr) {
  if (stddev_ <= 0.0) return;
  assert(bgr.type() == CV_8UC3);
  // Box-Muller on the raw 64-bit draws rather than std::normal_distribution, whose
  // algorithm differs between standard libraries: the same seed gives the same image
  // with any compiler.
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  const double two_pi = 2.0 * M_PI;
  for (int r = 0; r < bgr.rows; ++r) {
    std::uint8_t* row = bgr.ptr<std::uint8_t>(r);
    const int n = bgr.cols * 3;
    for (int i = 0; i < n; i += 2) {
      const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * kScale;  // (0, 1]
      const double u2 = static_cast<double>(rng_() >> 11) * kScale;          // [0, 1)
      const double radius = stddev_ * std::sqrt(-2.0 * std::log(u1));
      const double z[2] = {radius * std::cos(two_pi * u2), radius * std::sin(two_pi * u2)};
      for (int k = 0; k < 2 && i + k < n; ++k) {
        const double v = std::round(row[i + k] + z[k]);
        row[i + k] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
      }
    }
  }
}

}  // namespace eyehand::render
