// Validators for counts, seeds, numbers and durations on the command line: the one
// checked parser of a number given there, as strict as the rig file's. Each accepts the
// whole argument only (no "12abc", no empty string, no wrap-around of "-1" into 2^64-1),
// and its message states the accepted range and echoes the argument cut and escaped, so
// `--frames -1`, `--seed ""` and `--seconds 1e12` all say what would be right.
#pragma once

#include "model/input_file.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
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
        if (!text.empty() && ec == std::errc() && ptr == text.data() + text.size() && v >= lo && v <= hi) return {};
        return "expected an integer in " + range + ", got '" + model::quote_for_message(text) + "'";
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
        return "expected seconds in " + range + ", got '" + model::quote_for_message(text) + "'";
      },
      "SECONDS in " + range);
}

// Largest K of `--every K`: a frame every 10,000 ticks is 400 s of the default rig.
inline constexpr long long kMaxEvery = 10'000;

// A seed: an unsigned 64-bit integer written in decimal digits only (no sign, no
// exponent), as the rig file's `seed:` takes it.
inline CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (digits && ec == std::errc() && ptr == text.data() + text.size()) return {};
        return "expected a seed, an integer in [0, 18446744073709551615], got '" + model::quote_for_message(text) + "'";
      },
      "SEED in [0, 2^64-1]");
}

// A finite number in (0, hi], in `unit`. CLI11's PositiveNumber would print its upper
// bound, DBL_MAX, as 309 digits.
inline CLI::Validator positive_up_to(double hi, const std::string& unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(0, %g]%s%s", hi, unit.empty() ? "" : " ", unit.c_str());
  const std::string range = buf;
  return CLI::Validator(
      [hi, range](std::string& text) -> std::string {
        double v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (!text.empty() && ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(v) && v > 0 && v <= hi)
          return {};
        return "expected a number in " + range + ", got '" + model::quote_for_message(text) + "'";
      },
      "NUMBER in " + range);
}

// A finite number in [lo, hi], in `unit`.
inline CLI::Validator number_in(double lo, double hi, const std::string& unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%g, %g]%s%s", lo, hi, unit.empty() ? "" : " ", unit.c_str());
  const std::string range = buf;
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (!text.empty() && ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(v) && v >= lo && v <= hi)
          return {};
        return "expected a number in " + range + ", got '" + model::quote_for_message(text) + "'";
      },
      "NUMBER in " + range);
}

}  // namespace eyehand::cli
