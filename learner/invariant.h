// The one way learner code stops on a broken internal invariant: a bug in this library, never
// bad input (bad input throws, naming the value). Prints which invariant failed and where, then
// aborts, so the failure is loud and a debugger or core dump shows the state.
#pragma once

namespace eyehand::learner {

[[noreturn]] void invariant_violated(const char* invariant, const char* file, int line);

}  // namespace eyehand::learner

// EYEHAND_LEARNER_INVARIANT(condition): aborts through invariant_violated when condition is false.
// Checked in every build type (it guards cheap, rare checks, not hot loops).
#define EYEHAND_LEARNER_INVARIANT(condition) \
  ((condition) ? static_cast<void>(0) : ::eyehand::learner::invariant_violated(#condition, __FILE__, __LINE__))
