// The papers' claims, each a function from our metrics to a verdict: the reports print
// what is decided here, and each criterion is tested on its own (tests/protocols/verdicts_test.cc).
#pragma once

#include <string>

namespace eyehand::protocols {

// Whether a claim holds in our run. `reason` says why it does not hold, or where the
// report explains it; it is empty when the claim holds.
struct Verdict {
  bool holds = false;
  std::string reason;
};

// "**holds**", or "**does not hold** (why: <reason>)", so that no failed verdict stands
// without its explanation.
std::string verdict_text(const Verdict& verdict);

// The first paper: histogram equalisation against uniform neurons. A paired bootstrap
// interval of (HE - uniform) RMSE shows a difference only when it excludes 0 (any unit).
Verdict he_uniform_difference_shown(double ci95_lo, double ci95_hi);

// The first paper's wrong directions, reading (2): errors heavy-tailed, most small and a few
// large. Holds when both joints' error kurtosis is above kHeavyTailKurtosis (a Gaussian's is 3).
inline constexpr double kHeavyTailKurtosis = 3.5;
Verdict errors_heavier_tailed_than_gaussian(double kurtosis_joint0, double kurtosis_joint1);

// The second paper (pointing without depth); errors are test-set means in cm.

// Conclusion 1 for one measure (hand position or pointing accuracy): "the SRC network
// performs best", and the ELM is no worse than the MLP. A tie holds.
struct LearnerTestMeans {
  double mlp_cm, elm_cm, src_cm;
};
struct LearnerOrder {
  Verdict src_no_worse_than_elm, elm_no_worse_than_mlp;
};
LearnerOrder learner_order(const LearnerTestMeans& means);

// Conclusion 2: the reservoir's test hand position error strictly under the paper's
// (Tab. 1, SRC).
Verdict reservoir_under_paper_hand_error(double src_test_hand_cm);

// Conclusion 3: from pixels the network points but does not recover depth: the pixels ->
// ball error at least kDepthNotRecoveredRatio times the pixels -> joints hand error.
inline constexpr double kDepthNotRecoveredRatio = 3.0;
Verdict pixels_do_not_recover_depth(double pixels_ball_cm, double pixels_joints_cm);

// Conclusion 4: 3-D input does much better: for joints and for the hand, the error from
// pixels at least kCoordinatesBetterRatio times that from coordinates.
inline constexpr double kCoordinatesBetterRatio = 1.5;
struct PixelsAgainstCoordinates {
  double pixels_joints_cm, pixels_hand_cm, coords_joints_cm, coords_hand_cm;
};
Verdict coordinates_do_much_better(const PixelsAgainstCoordinates& errors);

// "The error increases with increasing distance of the ball": the farther half of the test
// balls' mean pointing error more than kGrowsWithDistanceRatio times the nearer half's.
inline constexpr double kGrowsWithDistanceRatio = 1.2;
Verdict pointing_error_grows_with_distance(double nearer_half_cm, double farther_half_cm);

}  // namespace eyehand::protocols
