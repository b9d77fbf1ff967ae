#include "tools/protocols/verdicts.h"

#include "model/core/number_text.h"
#include "tools/protocols/paper_figures.h"

namespace eyehand::protocols {
namespace {

// Where the pointing report explains a conclusion that does not hold.
const char* const kWhyRestarts = "the averages over the restarts, next";
const char* const kWhyBelow = "below, under Why";
const char* const kWhyDocs = "docs/experiments.md, \"Pointing: when pixels do not recover depth\", measures the conditions";

Verdict verdict(bool holds, const std::string& why) { return {holds, holds ? std::string() : why}; }

}  // namespace

std::string verdict_text(const Verdict& v) {
  return v.holds ? "**holds**" : "**does not hold** (why: " + v.reason + ")";
}

Verdict he_uniform_difference_shown(double ci95_lo, double ci95_hi) {
  return verdict(ci95_lo > 0 || ci95_hi < 0, "not significant");
}

Verdict errors_heavier_tailed_than_gaussian(double kurtosis_joint0, double kurtosis_joint1) {
  return verdict(kurtosis_joint0 > kHeavyTailKurtosis && kurtosis_joint1 > kHeavyTailKurtosis,
                 "kurtosis " + fixed_number(kHeavyTailKurtosis, 1) + " or less on one");
}

LearnerOrder learner_order(const LearnerTestMeans& m) {
  return {verdict(m.src_cm <= m.elm_cm, kWhyRestarts), verdict(m.elm_cm <= m.mlp_cm, kWhyRestarts)};
}

Verdict reservoir_under_paper_hand_error(double src_test_hand_cm) {
  return verdict(src_test_hand_cm < kPaperTable1Src.hand.test.mean, kWhyDocs);
}

Verdict pixels_do_not_recover_depth(double pixels_ball_cm, double pixels_joints_cm) {
  return verdict(pixels_ball_cm >= kDepthNotRecoveredRatio * pixels_joints_cm, kWhyBelow);
}

Verdict coordinates_do_much_better(const PixelsAgainstCoordinates& e) {
  return verdict(e.coords_joints_cm * kCoordinatesBetterRatio <= e.pixels_joints_cm &&
                     e.coords_hand_cm * kCoordinatesBetterRatio <= e.pixels_hand_cm,
                 kWhyBelow);
}

Verdict pointing_error_grows_with_distance(double nearer_half_cm, double farther_half_cm) {
  return verdict(farther_half_cm > kGrowsWithDistanceRatio * nearer_half_cm,
                 "the farther half's mean error is not above " + fixed_number(kGrowsWithDistanceRatio, 1) +
                     " times the nearer half's");
}

}  // namespace eyehand::protocols
