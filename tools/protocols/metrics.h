// Error measures used by the papers' evaluations. Rows are samples, columns outputs.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace eyehand::protocols {

// Root-mean-square error per column. Throws std::invalid_argument on a shape mismatch
// or no rows.
Eigen::VectorXd rmse(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual);

// The first paper's wrong-direction ratio per column: the fraction of ALL samples whose
// actual change exceeds `threshold` in magnitude while the predicted change has the
// opposite sign (a zero prediction is not a wrong direction).
Eigen::VectorXd wrong_direction_ratio(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual,
                                      double threshold);

// The wrong-direction ratio a predictor would have on these actual changes if its error
// on column c were Gaussian with standard deviation error_sd[c] and did not depend on the
// change: (1/N) sum over |actual| > threshold of Phi(-|actual| / error_sd). It tells
// whether an RMSE and a wrong-direction ratio can belong to one such predictor: fewer
// wrong directions than this need errors that shrink with the change. Throws
// std::invalid_argument on no rows, a size mismatch or an error_sd that is not positive.
Eigen::VectorXd change_independent_wrong_direction(const Eigen::MatrixXd& actual, const Eigen::VectorXd& error_sd,
                                                   double threshold);

// RMSE of column `column` over the rows whose |key| falls in [edges[b], edges[b+1]), one
// value per bin (NaN for an empty bin); the last bin is closed. E.g. stage 2's error on one
// joint by the size of the other joint's change. Throws std::invalid_argument on a shape
// mismatch, fewer than two edges or edges not increasing.
std::vector<double> rmse_by_magnitude(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual,
                                      Eigen::Index column, const Eigen::VectorXd& key,
                                      const std::vector<double>& edges);

// The shape of the errors predicted - actual per column: Pearson's kurtosis (the fourth
// central moment over the squared variance: 3 for a Gaussian, more for heavier tails) and
// the share of errors beyond 3 RMSE (0.27 % for a zero-mean Gaussian). Heavy tails are one
// reading of how the first paper's RMSE and wrong-direction ratio fit together
// (docs/experiments.md). Throws std::invalid_argument on a shape mismatch or no rows.
struct ErrorTails {
  Eigen::VectorXd kurtosis, beyond_3_rmse;
};
ErrorTails error_tails(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual);

// How changes spread, per column: the median |change| and the share with |change| < small.
// (Changes even over [-6, 6] deg: median 3 deg, 8.3 % below 0.5 deg.) Throws
// std::invalid_argument on no rows.
struct ChangeSpread {
  Eigen::VectorXd median_abs, share_below;
};
ChangeSpread change_spread(const Eigen::MatrixXd& changes, double small);

struct MeanVar {
  double mean = 0.0;
  double var = 0.0;  // population variance (divides by n), as the papers' tables
};
MeanVar mean_var(const Eigen::VectorXd& values);

// Row-wise Euclidean distances between two point sets (rows are points).
Eigen::VectorXd row_distances(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// Residual RMSE per output column of the least-squares affine map inputs -> outputs: one
// map over all rows, and (`groups` given) one map per group, pooled. Tells how much of a
// learner's error any single map from these inputs must keep (the first paper's stage 2
// maps pixel differences to joint changes with one map for every origin).
struct AffineFitResidual {
  Eigen::VectorXd global;
  Eigen::VectorXd per_group;
};
AffineFitResidual affine_fit_residual(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs,
                                      const std::vector<int>& groups = {});

// Paired bootstrap of rmse(pred_a) - rmse(pred_b) on the same samples, per column: the
// observed difference and the 2.5 % and 97.5 % percentiles of `resamples` resampled ones.
// Without `groups` rows are resampled with replacement; with them whole groups are (a
// cluster bootstrap: samples of one stage-2 origin are not independent of each other).
// Draws come from `seed`. Throws std::invalid_argument on shape mismatches, no rows or
// resamples < 10.
struct PairedDifference {
  Eigen::VectorXd observed, lo, hi;
  // Whether the interval excludes zero, per column.
  bool significant(Eigen::Index column) const { return lo[column] > 0 || hi[column] < 0; }
};
PairedDifference paired_bootstrap_rmse(const Eigen::MatrixXd& pred_a, const Eigen::MatrixXd& pred_b,
                                       const Eigen::MatrixXd& actual, int resamples, std::uint64_t seed,
                                       const std::vector<int>& groups = {});

}  // namespace eyehand::protocols
