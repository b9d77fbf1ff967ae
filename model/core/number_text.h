// Numbers as text and back, independent of the C locale: std::to_chars / std::from_chars
// always use '.', whatever a host program (a Python interpreter, a test) set with
// setlocale, so a file written under de_DE.UTF-8 reads back anywhere, bit for bit.
// snprintf("%g") and strtod follow LC_NUMERIC and would write or expect "0,5".
// Header-only and standard-library-only: every layer that writes numbers uses it.
#pragma once

#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace eyehand {

// The shortest text that reads back as exactly v ("0.1", "1e+300", "nan", "-inf").
inline std::string exact_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// v with a fixed number of digits after the point ("3.14"); "-" for NaN and infinities,
// which reports print as a missing value.
inline std::string fixed_number(double v, int digits) {
  if (!(v - v == 0)) return "-";
  char buf[352];  // DBL_MAX in fixed notation is 309 digits, plus the fraction
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, digits < 0 ? 0 : digits > 17 ? 17 : digits);
  if (r.ec != std::errc{}) return exact_number(v);
  return std::string(buf, r.ptr);
}

// The whole of text as a double, or nothing: no leading '+' or spaces, no trailing
// characters. Accepts what exact_number writes (inf and nan included).
inline std::optional<double> parse_number(std::string_view text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (r.ec != std::errc{} || r.ptr != end || text.empty()) return std::nullopt;
  return v;
}

}  // namespace eyehand
