#include "learner/invariant.h"

#include <cstdio>
#include <cstdlib>

namespace eyehand::learner {

void invariant_violated(const char* invariant, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: eyehand learner invariant violated: %s (a bug in eyehand, please report it)\n", file,
               line, invariant);
  std::fflush(stderr);
  std::abort();
}

}  // namespace eyehand::learner
