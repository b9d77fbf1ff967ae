// A broken contract found by a fuzz target. The target prints what it found and aborts, so
// that libFuzzer counts the input as a crash and keeps it (WORKDIR/crashes, see README.md);
// a plain exception would be mistaken for one of the parser's own, documented errors.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace eyehand::fuzz {

[[noreturn]] inline void finding(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "fuzz finding: %s%s%s\n", what, detail.empty() ? "" : ": ", detail.c_str());
  std::abort();
}

}  // namespace eyehand::fuzz
