// Running another program (gnuplot, ffmpeg, sbatch) from an argument vector: no shell
// ever sees the arguments, so a path with a quote, a space or a ';' is passed as it is and
// cannot run anything else. The one home of starting a child process and reading its output.
#pragma once

#include <string>
#include <vector>

namespace eyehand::protocols {

struct ChildResult {
  bool started = false;  // false: argv[0] was not found or could not be executed
  int wait_status = 0;   // as waitpid gives it (WIFEXITED, WEXITSTATUS, WIFSIGNALED)
  std::string output;    // standard output and standard error together
  bool succeeded() const;  // started and exited with status 0
  std::string describe() const;  // "exit status 2", "killed by signal 9 (Killed)", "not found"
};

// Starts argv[0] (searched in PATH) with posix_spawnp, waits for it and returns what it printed.
// Throws std::invalid_argument on an empty argv, std::runtime_error when no pipe can be made.
ChildResult run_program(const std::vector<std::string>& argv);

}  // namespace eyehand::protocols
