// A double as text that reads back (strtod) as the same double: 17 significant digits.
// For CSV files that are read again and for values quoted in error messages.
#pragma once

#include <cstdio>
#include <string>

namespace eyehand::protocols {

inline std::string exact_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace eyehand::protocols
