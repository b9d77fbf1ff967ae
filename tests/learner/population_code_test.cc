#include "learner/population_code.h"

#include "learner/neuron_allocation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace eyehand::learner {
namespace {

PopulationCode sensory_grid(double sigma) {
  return PopulationCode::isotropic({uniform_centres(10), uniform_centres(10), uniform_centres(10)}, sigma);
}

TEST(PopulationCode, UntruncatedActivityIsTheNormalisedGaussian) {
  // Independent check against the formula on a small 2-D grid.
  const PopulationCode p = PopulationCode::isotropic({{0.1, 0.5, 0.9}, {0.2, 0.7}}, 0.3);
  const Eigen::Vector2d x(0.4, 0.3);
  const Eigen::VectorXd a = p.encode_untruncated(x);
  double sum = 0;
  Eigen::VectorXd expect(6);
  const double c0[] = {0.1, 0.5, 0.9}, c1[] = {0.2, 0.7};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) {
      const double d2 = std::pow(c0[i] - x[0], 2) + std::pow(c1[j] - x[1], 2);
      sum += expect[i * 2 + j] = std::exp(-d2 / (2 * 0.09));
    }
  expect /= sum;
  EXPECT_LT((a - expect).cwiseAbs().maxCoeff(), 1e-15);
  // Every neuron is within 3 sigma here, so the truncated activities are the same.
  EXPECT_LT((p.encode_dense(x) - expect).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(p.centre_of(3, 0), 0.5);  // flat 3 = (1, 1)
  EXPECT_DOUBLE_EQ(p.centre_of(3, 1), 0.7);
}

TEST(PopulationCode, SparseEqualsDenseAndSumsToOne) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-0.2, 1.2);
  for (double sigma : {0.02, 0.05, 0.1, 0.3}) {
    const PopulationCode p = sensory_grid(sigma);
    for (int t = 0; t < 200; ++t) {
      const Eigen::Vector3d x(U(rng), U(rng), U(rng));
      const SparseActivity s = p.encode(x);
      const Eigen::VectorXd dense = p.encode_dense(x);
      EXPECT_LT((s.dense(p.size()) - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.maxCoeff()) << sigma;
      double sum = 0;
      for (double v : s.value) sum += v;
      EXPECT_NEAR(sum, 1.0, 1e-14);
      EXPECT_TRUE(std::is_sorted(s.index.begin(), s.index.end()));
    }
  }
}

TEST(PopulationCode, DefaultCutoffIsTheThreeSigmaRule) {
  EXPECT_EQ(kDefaultActivityCutoff, std::exp(-4.5));
  // Input on a neuron centre: exactly the neurons within 3 sigma are kept. Spacing 0.1 and
  // sigma 0.0334 put the neighbours 2.99 sigma away (kept), sigma 0.0332 at 3.01 (dropped).
  const auto on_centre_count = [](double sigma) {
    return PopulationCode::isotropic({uniform_centres(10)}, sigma).encode(Eigen::Matrix<double, 1, 1>(0.45)).nonzeros();
  };
  EXPECT_EQ(on_centre_count(0.1 / 2.99), 3u);
  EXPECT_EQ(on_centre_count(0.1 / 3.01), 1u);
}

TEST(PopulationCode, SparseIsActuallySparseForNarrowTuning) {
  const PopulationCode p = sensory_grid(0.02);
  // Halfway between two centres (2.5 sigma from each), the next ones are 7.5 sigma away.
  EXPECT_EQ(p.encode(Eigen::Vector3d(0.5, 0.5, 0.5)).nonzeros(), 8u);
  // sigma 0.035, spacing 0.1 (the benchmark's network): z^2 <= z_nearest^2 + 9 admits at most 3
  // neurons per dimension anywhere (3 on a centre, 2 halfway), so at most 27 of 1000.
  const PopulationCode q = sensory_grid(0.035);
  EXPECT_EQ(q.encode(Eigen::Vector3d(0.45, 0.55, 0.65)).nonzeros(), 27u);
  EXPECT_EQ(q.encode(Eigen::Vector3d(0.5, 0.6, 0.7)).nonzeros(), 8u);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int t = 0; t < 2000; ++t) ASSERT_LE(q.encode(Eigen::Vector3d(U(rng), U(rng), U(rng))).nonzeros(), 27u);
}

// The truncation's effect against the untruncated Gaussian of SPEC 3. Bound, per dimension: the
// dropped neurons' share of the 1-D activity m_d (computed from the untruncated 1-D factors);
// the D-dimensional truncated activity is the untruncated one restricted to the kept box and
// renormalised, so its L1 distance from the untruncated one is 2 (1 - prod_d (1 - m_d)).
TEST(PopulationCode, TruncationChangesTheActivitiesByTheDroppedMassOnly) {
  const PopulationCode p = sensory_grid(0.035);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 300; ++t) {
    const Eigen::Vector3d x(U(rng), U(rng), U(rng));
    const Eigen::VectorXd truncated = p.encode(x).dense(p.size()), full = p.encode_untruncated(x);
    double kept_share = 1.0;
    for (int d = 0; d < 3; ++d) {
      const std::vector<double> f = p.factors(d, x[d]);  // untruncated, sums to 1
      const double peak = *std::max_element(f.begin(), f.end());
      double dropped = 0.0;
      for (double v : f) dropped += v < kDefaultActivityCutoff * peak ? v : 0.0;
      kept_share *= 1.0 - dropped;
    }
    const double l1 = (truncated - full).cwiseAbs().sum();
    EXPECT_NEAR(l1, 2.0 * (1.0 - kept_share), 1e-12) << t;
    worst = std::max(worst, l1);
  }
  // On this grid (spacing 2.86 sigma) at most one neuron per dimension lies near the 3-sigma
  // boundary and the next is 5.7 sigma further out, so a dimension drops less than a share c =
  // exp(-4.5) of its activity, and the L1 change is below 2 (1 - (1 - c)^3) = 0.065.
  const double c = kDefaultActivityCutoff;
  EXPECT_LT(worst, 2.0 * (1.0 - (1.0 - c) * (1.0 - c) * (1.0 - c)));
  std::printf("largest L1 change of the activity by 3-sigma truncation (sigma 0.035): %.4f\n", worst);
}

TEST(PopulationCode, FarOutsideInputFiresTheNearestNeuron) {
  const PopulationCode p = sensory_grid(0.02);
  // exp(-(1e3)^2 / 8e-4) underflows to 0 for every neuron in absolute terms.
  const SparseActivity s = p.encode(Eigen::Vector3d(-1e3, 0.55, 1e3));
  // Only neuron 0 along dimension 0 and neuron 9 along dimension 2; along dimension 1 the
  // neuron at 0.55 alone (its neighbours are 5 sigma away).
  ASSERT_EQ(s.nonzeros(), 1u);
  EXPECT_EQ(s.index[0], 0 * 100 + 5 * 10 + 9);
  EXPECT_EQ(s.value[0], 1.0);
  // With a cutoff of 1e-14 (8 sigma) the neighbours, with factor exp(-12.5), are kept too.
  const PopulationCode wide = PopulationCode::isotropic({uniform_centres(10), uniform_centres(10), uniform_centres(10)}, 0.02, 1e-14);
  const SparseActivity w = wide.encode(Eigen::Vector3d(-1e3, 0.55, 1e3));
  ASSERT_EQ(w.nonzeros(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(w.index[k], 0 * 100 + (4 + k) * 10 + 9);
  EXPECT_NEAR(w.value[1], 1.0 / (1.0 + 2.0 * std::exp(-12.5)), 1e-15);
  const Eigen::VectorXd dense = p.encode_dense(Eigen::Vector3d(-1e3, 0.55, 1e3));
  EXPECT_TRUE(dense.allFinite());
  EXPECT_NEAR(dense.sum(), 1.0, 1e-14);
}

TEST(PopulationCode, NonFiniteOrWrongSizeInputThrows) {
  const PopulationCode p = sensory_grid(0.05);
  EXPECT_THROW(p.encode(Eigen::Vector3d(0.1, std::nan(""), 0.2)), std::invalid_argument);
  EXPECT_THROW(p.encode(Eigen::Vector3d(0.1, INFINITY, 0.2)), std::invalid_argument);
  EXPECT_THROW(p.encode(Eigen::Vector2d(0.1, 0.2)), std::invalid_argument);
  EXPECT_THROW(p.encode_dense(Eigen::Vector3d(0.1, std::nan(""), 0.2)), std::invalid_argument);
  EXPECT_THROW(p.encode_untruncated(Eigen::Vector3d(0.1, std::nan(""), 0.2)), std::invalid_argument);
}

TEST(PopulationCode, ConstructorRejectsBadShapes) {
  EXPECT_THROW(PopulationCode({}, {}), std::invalid_argument);
  EXPECT_THROW(PopulationCode({{0.5}}, {{0.0}}), std::invalid_argument);
  EXPECT_THROW(PopulationCode({{0.5, 0.6}}, {{0.1}}), std::invalid_argument);
  EXPECT_THROW(PopulationCode::isotropic({{0.5}}, 0.1, 0.0), std::invalid_argument);
}

TEST(PopulationCode, PerNeuronSigmaMatchesDense) {
  const PopulationCode p({{0.1, 0.2, 0.6, 0.9}, {0.3, 0.8}}, {{0.02, 0.05, 0.1, 0.04}, {0.1, 0.03}});
  for (double x0 : {0.0, 0.15, 0.4, 0.95})
    for (double x1 : {0.2, 0.55}) {
      const Eigen::Vector2d x(x0, x1);
      EXPECT_LT((p.encode(x).dense(p.size()) - p.encode_dense(x)).cwiseAbs().maxCoeff(), 1e-13);
    }
}

}  // namespace
}  // namespace eyehand::learner
