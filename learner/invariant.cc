#include "learner/invariant.h"

namespace eyehand::learner {

InvariantViolation::InvariantViolation(const char* invariant, const char* file, int line)
    : std::logic_error(std::string(file) + ":" + std::to_string(line) + ": eyehand learner invariant violated: " + invariant +
                       " (a bug in eyehand, please report it)"),
      invariant_(invariant),
      file_(file),
      line_(line) {}

void invariant_violated(const char* invariant, const char* file, int line) { throw InvariantViolation(invariant, file, line); }

}  // namespace eyehand::learner
