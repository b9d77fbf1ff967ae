// The one way learner code stops on a broken internal invariant: a bug in this library, never
// bad input (bad input throws std::invalid_argument, naming the value). It throws
// InvariantViolation, which says which invariant failed and where: loud where nothing catches
// it (std::terminate prints it), and survivable by a host that must not die with the library
// (the Python module raises it as eyehand.InvariantError instead of killing the interpreter).
#pragma once

#include <stdexcept>
#include <string>

namespace eyehand::learner {

// "FILE:LINE: eyehand learner invariant violated: CONDITION (a bug in eyehand, please report it)".
class InvariantViolation : public std::logic_error {
 public:
  InvariantViolation(const char* invariant, const char* file, int line);
  const std::string& invariant() const { return invariant_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string invariant_, file_;
  int line_;
};

// Throws InvariantViolation.
[[noreturn]] void invariant_violated(const char* invariant, const char* file, int line);

}  // namespace eyehand::learner

// EYEHAND_LEARNER_INVARIANT(condition): throws InvariantViolation when condition is false.
// Checked in every build type (it guards cheap, rare checks, not hot loops).
#define EYEHAND_LEARNER_INVARIANT(condition) \
  ((condition) ? static_cast<void>(0) : ::eyehand::learner::invariant_violated(#condition, __FILE__, __LINE__))
