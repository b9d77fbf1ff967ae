#include "sim/render/sensor_noise.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <random>

namespace eyehand::render {
namespace {
// SplitMix64's finaliser: a bijective 64-bit mixer whose outputs pass BigCrush for
// consecutive inputs, which is what a counter-based draw feeds it.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

SensorNoise::SensorNoise(double stddev, std::uint64_t seed) : stddev_(stddev), key_(mix(seed ^ 0x6a09e667f3bcc909ULL)) {
  if (stddev_ <= 0.0) return;
  // Box-Muller on the raw 64-bit draws rather than std::normal_distribution, whose
  // algorithm differs between standard libraries: the same seed gives the same image
  // with any compiler.
  std::mt19937_64 rng(seed);
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  table_.resize(1 << 16);
  for (std::size_t i = 0; i < table_.size(); i += 2) {
    const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * kScale;  // (0, 1]
    const double u2 = static_cast<double>(rng() >> 11) * kScale;          // [0, 1)
    const double radius = stddev_ * std::sqrt(-2.0 * std::log(u1));
    table_[i] = static_cast<std::int16_t>(std::clamp(std::round(radius * std::cos(2 * M_PI * u2)), -255.0, 255.0));
    table_[i + 1] = static_cast<std::int16_t>(std::clamp(std::round(radius * std::sin(2 * M_PI * u2)), -255.0, 255.0));
  }
}

void SensorNoise::apply(cv::Mat& bgr, std::uint64_t exposure, std::uint32_t stream, cv::Point origin) const {
  if (stddev_ <= 0.0) return;
  assert(bgr.type() == CV_8UC3);
  const std::uint64_t frame_key = mix(key_ ^ mix(exposure * 0x9e3779b97f4a7c15ULL + stream));
  const auto add = [this](std::uint8_t& channel, std::uint64_t bits) {
    channel = static_cast<std::uint8_t>(std::clamp(channel + table_[bits & 0xffff], 0, 255));
  };
  for (int r = 0; r < bgr.rows; ++r) {
    std::uint8_t* px = bgr.ptr<std::uint8_t>(r);
    // Each row of each exposure has its own random key and a pixel's counter is that key
    // plus its column: the counters of two rows overlap only if their keys come within a
    // row's width of each other (about 2^-54 a pair), where one key plus (row << 32) would
    // let two exposures' noise be shifted copies of each other (about 2^-22 a pair).
    const std::uint64_t row_key = mix(frame_key + static_cast<std::uint64_t>(origin.y + r));
    for (int c = 0; c < bgr.cols; ++c, px += 3) {
      const std::uint64_t bits = mix(row_key + static_cast<std::uint64_t>(origin.x + c));
      add(px[0], bits);
      add(px[1], bits >> 16);
      add(px[2], bits >> 32);
    }
  }
}

}  // namespace eyehand::render
