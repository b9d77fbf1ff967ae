#include "learner/invariant.h"

#include <gtest/gtest.h>

#include <regex>

namespace eyehand::learner {
namespace {

// A broken invariant stops loudly and says which one: the condition's text and its place,
// as a typed exception a host can catch (an abort would kill a Python interpreter).
TEST(LearnerInvariant, ABrokenInvariantThrowsNamingIt) {
  const int levels_reached = 3, levels = 4;
  int line = 0;
  try {
    line = __LINE__ + 1;
    EYEHAND_LEARNER_INVARIANT(levels_reached == levels);
    FAIL() << "a broken invariant passed";
  } catch (const InvariantViolation& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("invariant_test\\.cc:[0-9]+: eyehand learner invariant violated: "
                                                       "levels_reached == levels")))
        << e.what();
    EXPECT_EQ(e.invariant(), "levels_reached == levels");
    EXPECT_EQ(e.line(), line);
  }
  EYEHAND_LEARNER_INVARIANT(levels_reached + 1 == levels);  // holds: nothing happens
}

// Nothing catches it: std::terminate still ends the process loudly, naming the invariant.
TEST(LearnerInvariant, AnUncaughtViolationStillEndsTheProgramNamingIt) {
  const auto unguarded = []() noexcept { invariant_violated("a == b", "here.cc", 7); };
  EXPECT_DEATH(unguarded(), "here.cc:7: eyehand learner invariant violated: a == b");
}

}  // namespace
}  // namespace eyehand::learner
