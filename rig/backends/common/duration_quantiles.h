// Quantiles of a stream of durations in fixed memory, for statistics that run as long as
// a device does (a twin's step times, a camera's stamp lags and pair gaps): a histogram
// of logarithmic bins, each 1 % wide, from 1 us to 1000 s. Every quantile it gives lies in
// the bin of the exact one (within 1 %, or below 1 us), however many values came before.
// add() is O(1) and never allocates, so a real-time loop can call it; quantile() walks
// the bins (about 2,100) and belongs on whichever thread reports. Not synchronised:
// guard it as any other value shared between threads.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace eyehand::rig::device {

class DurationQuantiles {
 public:
  static constexpr double kLowest = 1e-6;   // s: the first bin holds everything below
  static constexpr double kHighest = 1e3;   // s: the last bin holds everything above
  static constexpr double kBinRatio = 1.01; // each bin's upper edge over its lower

  // A duration, s. A negative one counts as 0 (two clocks read a hair apart); NaN is a
  // bug in the caller and is not counted.
  void add(double seconds) {
    if (std::isnan(seconds)) return;
    seconds = std::max(seconds, 0.0);
    ++bins_[bin_of(seconds)];
    if (count_ == 0 || seconds < min_) min_ = seconds;
    if (count_ == 0 || seconds > max_) max_ = seconds;
    ++count_;
  }

  std::uint64_t count() const { return count_; }
  double min() const { return count_ ? min_ : 0; }
  double max() const { return count_ ? max_ : 0; }

  // The value of rank round(q (n - 1)) among the n added (q = 0.5: the median, 1: the
  // largest), s: the geometric centre of its bin, kept within [min, max]. 0 when empty.
  double quantile(double q) const {
    if (count_ == 0) return 0;
    q = std::clamp(q, 0.0, 1.0);
    const auto rank = static_cast<std::uint64_t>(std::llround(q * static_cast<double>(count_ - 1)));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < bins_.size(); ++b) {
      seen += bins_[b];
      if (seen > rank) return std::clamp(centre_of(b), min_, max_);
    }
    return max_;
  }

 private:
  // ln(kHighest / kLowest) = ln(1e9) over ln(kBinRatio), spelt out (std::log is not
  // constexpr), and one bin below kLowest and one from kHighest up.
  static constexpr std::size_t kBins = 2 + static_cast<std::size_t>(20.72326583694641 / 0.009950330853168083) + 1;
  static_assert(kBins > 2000 && kBins < 2200);

  static std::size_t bin_of(double s) {
    if (s < kLowest) return 0;
    if (!(s < kHighest)) return kBins - 1;  // infinity too, which no cast may see
    const double i = std::floor(std::log(s / kLowest) / std::log(kBinRatio));
    return std::min(kBins - 1, 1 + static_cast<std::size_t>(i));
  }
  // Bin 0 holds [0, kLowest); bin i >= 1 holds [kLowest r^(i-1), kLowest r^i).
  static double centre_of(std::size_t b) {
    if (b == 0) return 0.5 * kLowest;
    return kLowest * std::pow(kBinRatio, static_cast<double>(b) - 0.5);
  }

  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  double min_ = 0, max_ = 0;
};

}  // namespace eyehand::rig::device
