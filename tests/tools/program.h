// Running the eyehand program from a test: its output and exit code, and a scratch
// folder removed afterwards.
#pragma once

#include "tests/temp_dir.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <sys/wait.h>

namespace eyehand::testing {

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `ASSIGNMENTS eyehand ARGS` (as a shell would split them: "NAME=value ..." sets the
// program's environment); stdout and stderr together.
inline Result run_with_environment(const std::string& assignments, const std::string& args) {
  Result r;
  const std::string command = assignments + " " + quoted(EYEHAND_PROGRAM) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Runs `eyehand ARGS` (ARGS as a shell would split them); stdout and stderr together.
inline Result run(const std::string& args) { return run_with_environment("", args); }

}  // namespace eyehand::testing
