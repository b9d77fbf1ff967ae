// Validators for counts and durations on the command line. Each accepts the whole
// argument only (no "12abc"), and its message states the accepted range, so
// `--frames -1`, `--frames abc` and `--seconds 1e12` all say what would be right.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace eyehand::cli {

// Largest counts and durations accepted: far beyond any real run, far inside int.
inline constexpr long long kMaxCount = 100'000'000;
inline constexpr double kMaxSeconds = 1e6;

// An integer in [lo, hi].
inline CLI::Validator integer_in(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        long long v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc() && ptr == text.data() + text.size() && v >= lo && v <= hi) return {};
        return "expected an integer in " + range + ", got '" + text + "'";
      },
      "INT in " + range);
}

// A count of at least one.
inline CLI::Validator positive_count() { return integer_in(1, kMaxCount); }

// A number of seconds in (0, hi].
inline CLI::Validator seconds_up_to(double hi) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", hi);
  const std::string range = std::string("(0, ") + buf + "] s";
  return CLI::Validator(
      [hi, range](std::string& text) -> std::string {
        double v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(v) && v > 0 && v <= hi) return {};
        return "expected seconds in " + range + ", got '" + text + "'";
      },
      "SECONDS in " + range);
}

}  // namespace eyehand::cli
