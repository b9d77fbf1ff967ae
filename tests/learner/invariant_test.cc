#include "learner/invariant.h"

#include <gtest/gtest.h>

namespace eyehand::learner {
namespace {

// A broken invariant stops loudly and says which one: the condition's text and its place.
TEST(LearnerInvariant, ABrokenInvariantAbortsNamingIt) {
  const int levels_reached = 3, levels = 4;
  EXPECT_DEATH(EYEHAND_LEARNER_INVARIANT(levels_reached == levels),
               "invariant_test.cc:[0-9]+: eyehand learner invariant violated: levels_reached == levels");
  EYEHAND_LEARNER_INVARIANT(levels_reached + 1 == levels);  // holds: nothing happens
}

}  // namespace
}  // namespace eyehand::learner
