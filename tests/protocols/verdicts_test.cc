// Each verdict of verdicts.h on hand-built metrics, both outcomes and the boundary of its
// criterion; the expected outcomes are worked out from the claims' definitions.
#include "tools/protocols/verdicts.h"

#include <gtest/gtest.h>

namespace eyehand::protocols {
namespace {

const char* const kWhyRestarts = "the averages over the restarts, next";
const char* const kWhyBelow = "below, under Why";

TEST(Verdict, AFailedConclusionPointsAtItsExplanation) {
  EXPECT_EQ(verdict_text({true, ""}), "**holds**");
  EXPECT_EQ(verdict_text({false, "below, under Why"}), "**does not hold** (why: below, under Why)");
}

TEST(Verdict, HeAgainstUniformShowsADifferenceOnlyWhenTheIntervalExcludesZero) {
  EXPECT_TRUE(he_uniform_difference_shown(-0.5, -0.1).holds);  // HE better
  EXPECT_TRUE(he_uniform_difference_shown(0.1, 0.4).holds);    // HE worse is a difference too
  const Verdict straddles = he_uniform_difference_shown(-0.2, 0.3);
  EXPECT_FALSE(straddles.holds);
  EXPECT_EQ(straddles.reason, "not significant");
  // An end at 0 does not exclude it.
  EXPECT_FALSE(he_uniform_difference_shown(0.0, 0.3).holds);
  EXPECT_FALSE(he_uniform_difference_shown(-0.3, 0.0).holds);
}

TEST(Verdict, ErrorsAreHeavierTailedOnlyWithBothJointsKurtosisAboveThreeAndAHalf) {
  EXPECT_TRUE(errors_heavier_tailed_than_gaussian(4.0, 6.0).holds);
  EXPECT_TRUE(errors_heavier_tailed_than_gaussian(3.51, 3.6).holds);
  const Verdict gaussian = errors_heavier_tailed_than_gaussian(3.0, 3.0);
  EXPECT_FALSE(gaussian.holds);
  EXPECT_EQ(gaussian.reason, "kurtosis 3.5 or less on one");
  EXPECT_FALSE(errors_heavier_tailed_than_gaussian(3.5, 9.0).holds);  // exactly 3.5 is not above it
  EXPECT_FALSE(errors_heavier_tailed_than_gaussian(9.0, 2.0).holds);
}

TEST(Verdict, LearnerOrderHoldsForTheReservoirAheadAndForTies) {
  const LearnerOrder ordered = learner_order({3.0, 2.0, 1.5});  // MLP, ELM, SRC
  EXPECT_TRUE(ordered.src_no_worse_than_elm.holds);
  EXPECT_TRUE(ordered.elm_no_worse_than_mlp.holds);
  EXPECT_EQ(ordered.src_no_worse_than_elm.reason, "");
  const LearnerOrder tied = learner_order({2.0, 2.0, 2.0});
  EXPECT_TRUE(tied.src_no_worse_than_elm.holds);
  EXPECT_TRUE(tied.elm_no_worse_than_mlp.holds);
  const LearnerOrder reversed = learner_order({2.0, 2.5, 2.6});
  EXPECT_FALSE(reversed.src_no_worse_than_elm.holds);
  EXPECT_FALSE(reversed.elm_no_worse_than_mlp.holds);
  EXPECT_EQ(reversed.src_no_worse_than_elm.reason, kWhyRestarts);
  EXPECT_EQ(reversed.elm_no_worse_than_mlp.reason, kWhyRestarts);
  // Each comparison on its own: the ELM behind the MLP, the reservoir still ahead of it.
  const LearnerOrder mixed = learner_order({1.0, 2.0, 1.5});
  EXPECT_TRUE(mixed.src_no_worse_than_elm.holds);
  EXPECT_FALSE(mixed.elm_no_worse_than_mlp.holds);
}

TEST(Verdict, ReservoirHandErrorMustBeStrictlyUnderThePapers198Cm) {
  EXPECT_TRUE(reservoir_under_paper_hand_error(1.1).holds);
  EXPECT_TRUE(reservoir_under_paper_hand_error(1.979).holds);
  const Verdict equal = reservoir_under_paper_hand_error(1.98);
  EXPECT_FALSE(equal.holds);
  EXPECT_EQ(equal.reason, "docs/experiments.md, \"Pointing: when pixels do not recover depth\", measures the conditions");
  EXPECT_FALSE(reservoir_under_paper_hand_error(2.5).holds);
}

TEST(Verdict, DepthIsNotRecoveredFromThreeTimesTheJointMapsError) {
  EXPECT_TRUE(pixels_do_not_recover_depth(6.0, 2.0).holds);  // exactly 3x
  EXPECT_TRUE(pixels_do_not_recover_depth(14.0733, 1.98).holds);  // the paper's own 7.1x
  const Verdict learnt = pixels_do_not_recover_depth(5.99, 2.0);
  EXPECT_FALSE(learnt.holds);
  EXPECT_EQ(learnt.reason, kWhyBelow);
  EXPECT_FALSE(pixels_do_not_recover_depth(1.0, 2.0).holds);
}

TEST(Verdict, CoordinatesDoMuchBetterOnlyWhenBothOutputsGainOneAndAHalfTimes) {
  // Fields: pixels -> joints, pixels -> hand, coords -> joints, coords -> hand (cm).
  EXPECT_TRUE(coordinates_do_much_better({3.0, 3.0, 2.0, 2.0}).holds);  // exactly 1.5x for both
  EXPECT_TRUE(coordinates_do_much_better({1.98, 2.0171, 0.89349, 0.73071}).holds);  // the paper: 2.2x, 2.8x
  const Verdict hand_short = coordinates_do_much_better({3.0, 3.0, 2.0, 2.01});
  EXPECT_FALSE(hand_short.holds);
  EXPECT_EQ(hand_short.reason, kWhyBelow);
  EXPECT_FALSE(coordinates_do_much_better({2.99, 3.0, 2.0, 2.0}).holds);  // joints short
  EXPECT_FALSE(coordinates_do_much_better({1.0, 1.0, 2.0, 2.0}).holds);   // coordinates worse
}

TEST(Verdict, PointingErrorGrowsWithDistanceAboveOnePointTwoTimes) {
  EXPECT_TRUE(pointing_error_grows_with_distance(5.0, 6.01).holds);
  EXPECT_TRUE(pointing_error_grows_with_distance(2.0, 8.0).holds);
  const Verdict flat = pointing_error_grows_with_distance(5.0, 6.0);  // exactly 1.2x is not above it
  EXPECT_FALSE(flat.holds);
  EXPECT_EQ(flat.reason, "the farther half's mean error is not above 1.2 times the nearer half's");
  EXPECT_FALSE(pointing_error_grows_with_distance(5.0, 4.0).holds);
}

}  // namespace
}  // namespace eyehand::protocols
