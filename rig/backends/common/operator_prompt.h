// A yes/no question to the operator at the terminal, for what a program must not decide
// alone (re-arming a servo after a power loss, a large first move). Without a terminal on
// both stdin and stderr the answer is no: a batch job or a test never gets a yes.
#pragma once

#include <iostream>
#include <string>
#include <unistd.h>

namespace eyehand::rig::device {

inline bool operator_terminal() { return ::isatty(0) && ::isatty(2); }

// Prints `question` and " [y/N] " to stderr and reads one line from stdin; true only for
// "y" or "yes". Blocks until the operator answers.
inline bool operator_confirms(const std::string& question) {
  if (!operator_terminal()) return false;
  std::cerr << question << " [y/N] " << std::flush;
  std::string answer;
  if (!std::getline(std::cin, answer)) return false;
  return answer == "y" || answer == "Y" || answer == "yes";
}

}  // namespace eyehand::rig::device
