// libFuzzer target: the command line's checked number parsers (tools/eyehand/cli_ranges.h):
// counts, seeds, numbers and durations, each a CLI11 validator run on an argument's text.
//
// Input: the first byte picks the validator, the rest is the argument.
//
// Contract checked against an independent parse (strtoull / strtod, with the grammar the
// validator documents: decimal digits for integers and seeds, a whole finite number for the
// others): an accepted argument parses whole, without wrap-around, inside the stated range;
// a refused one gets a message that names the range and echoes at most 80 characters of the
// argument, escaped (no control byte reaches the terminal). A crash or a sanitizer report is
// a finding.
#include "tools/eyehand/cli_ranges.h"
#include "tests/fuzz/finding.h"

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

using eyehand::fuzz::finding;

namespace {

bool digits_only(const std::string& s, bool sign_allowed) {
  std::size_t start = sign_allowed && !s.empty() && s[0] == '-' ? 1 : 0;
  if (s.size() == start) return false;
  return s.find_first_not_of("0123456789", start) == std::string::npos;
}

// strtod over the whole text, in the grammar std::from_chars reads (no leading space or '+',
// no hex prefix): what the validators promise.
bool whole_number(const std::string& s, double& v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])) || s[0] == '+') return false;
  if (s.find_first_of("xXpP") != std::string::npos && s.find_first_of("nN") == std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  // ERANGE with a non-zero result is an underflow to a subnormal number, which is a number.
  return end == s.c_str() + s.size() && s.find('\0') == std::string::npos && (errno != ERANGE || (v != 0 && std::isfinite(v)));
}

void check_message(const std::string& message, const std::string& range) {
  if (message.find(range) == std::string::npos) finding("a refusal that does not state the range", message);
  for (unsigned char c : message) {
    if (c < 0x20 || c >= 0x7f) finding("a refusal with a raw control or non-ASCII byte");
  }
  // 80 characters echoed, each at most 4 once escaped ("\\x1b"), and the words around them.
  if (message.size() > 600) finding("a refusal that echoes the argument whole");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::string arg = text;
  switch (data[0] % 4) {
    case 0: {
      const std::string message = eyehand::cli::integer_in(-5, 100)(arg);
      errno = 0;
      const long long v = std::strtoll(text.c_str(), nullptr, 10);
      const bool ok = digits_only(text, true) && errno != ERANGE && text.find('\0') == std::string::npos && v >= -5 &&
                      v <= 100;
      if (message.empty() != ok) finding("integer_in disagrees with the independent parse", text.substr(0, 80));
      if (!ok) check_message(message, "[-5, 100]");
      break;
    }
    case 1: {
      const std::string message = eyehand::cli::seed_value()(arg);
      errno = 0;
      (void)std::strtoull(text.c_str(), nullptr, 10);  // digits only: no sign to wrap around
      const bool ok = digits_only(text, false) && errno != ERANGE && text.find('\0') == std::string::npos;
      if (message.empty() != ok) finding("seed_value disagrees with the independent parse", text.substr(0, 80));
      if (!ok) check_message(message, "[0, 18446744073709551615]");
      break;
    }
    case 2: {
      const std::string message = eyehand::cli::number_in(0, 100, "px")(arg);
      double v = 0;
      const bool ok = whole_number(text, v) && std::isfinite(v) && v >= 0 && v <= 100;
      if (message.empty() && !ok) finding("number_in accepted what the independent parse refuses", text.substr(0, 80));
      if (!message.empty()) check_message(message, "[0, 100] px");
      break;
    }
    default: {
      const std::string message = eyehand::cli::seconds_up_to(1e6)(arg);
      double v = 0;
      const bool ok = whole_number(text, v) && std::isfinite(v) && v > 0 && v <= 1e6;
      if (message.empty() && !ok) finding("seconds_up_to accepted what the independent parse refuses", text.substr(0, 80));
      if (!message.empty()) check_message(message, "(0, 1e+06] s");
      break;
    }
  }
  return 0;
}
