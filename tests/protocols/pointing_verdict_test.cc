// The pointing report's verdicts: a conclusion that does not hold says where its
// explanation is.
#include "tools/protocols/pointing_report.h"

#include <gtest/gtest.h>

namespace eyehand::protocols {
namespace {

TEST(PointingVerdict, AFailedConclusionPointsAtItsExplanation) {
  EXPECT_EQ(verdict_text(true, "below"), "**holds**");
  EXPECT_EQ(verdict_text(false, "below, under Why"), "**does not hold** (why: below, under Why)");
}

}  // namespace
}  // namespace eyehand::protocols
