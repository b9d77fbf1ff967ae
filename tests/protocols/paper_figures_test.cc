// The papers' figures checked against what the papers say of them, so that a mistyped
// digit in paper_figures.h shows.
#include "tools/protocols/paper_figures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace eyehand::protocols {
namespace {

// The first paper's four wrong-direction ratios are 49, 70, 117 and 218 wrong directions
// out of the same 4548 samples (SPEC section 4).
TEST(PaperFigures, WrongDirectionRatiosAreWholeCountsOfTheScoredSamples) {
  const double counts[4] = {49, 70, 117, 218};
  const double ratios[4] = {kPaperStage2WrongDirection[0], kPaperStage2WrongDirection[1],
                            kPaperStage2UniformWrongDirection[0], kPaperStage2UniformWrongDirection[1]};
  for (int i = 0; i < 4; ++i)  // the ratios' printed digits put each within 0.01 of its count
    EXPECT_NEAR(ratios[i] * kPaperStage2ScoredSamples, counts[i], 0.01) << "ratio " << i;
}

// The paper: HE improves stage 2 by 13.3 % and 16.2 % in RMSE, 58.1 % and 67.9 % in wrong
// directions, each relative to uniform neurons' figure.
TEST(PaperFigures, StageTwoImprovementsAreThePapersPercentages) {
  EXPECT_NEAR(100 * (1 - kPaperStage2RmseDeg[0] / kPaperStage2UniformRmseDeg[0]), 13.3, 0.05);
  EXPECT_NEAR(100 * (1 - kPaperStage2RmseDeg[1] / kPaperStage2UniformRmseDeg[1]), 16.2, 0.05);
  EXPECT_NEAR(100 * (1 - kPaperStage2WrongDirection[0] / kPaperStage2UniformWrongDirection[0]), 58.1, 0.05);
  EXPECT_NEAR(100 * (1 - kPaperStage2WrongDirection[1] / kPaperStage2UniformWrongDirection[1]), 67.9, 0.05);
}

// Tab. 2's pixels -> joints row is Tab. 1's reservoir (the same network): the same hand errors.
TEST(PaperFigures, PointingTableTwosJointRowIsTableOnesReservoir) {
  EXPECT_DOUBLE_EQ(kPaperTable2PixelsJoints.test.mean, kPaperTable1Src.hand.test.mean);
  EXPECT_DOUBLE_EQ(kPaperTable2PixelsJoints.test.var, kPaperTable1Src.hand.test.var);
  EXPECT_DOUBLE_EQ(kPaperTable2PixelsJoints.train.mean, kPaperTable1Src.hand.train.mean);
  EXPECT_DOUBLE_EQ(kPaperTable2PixelsJoints.train.var, kPaperTable1Src.hand.train.var);
}

}  // namespace
}  // namespace eyehand::protocols
