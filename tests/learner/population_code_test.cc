#include "learner/population_code.h"

#include "learner/neuron_allocation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace eyehand::learner {
namespace {

Eigen::VectorXd densify(const SparseActivity& a, int size) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(size);
  for (std::size_t k = 0; k < a.index.size(); ++k) d[a.index[k]] = a.value[k];
  return d;
}

PopulationCode sensory_grid(double sigma) {
  return PopulationCode::isotropic({uniform_centres(10), uniform_centres(10), uniform_centres(10)}, sigma);
}

TEST(PopulationCode, DenseActivityIsTheNormalisedGaussian) {
  // Independent check against the formula on a small 2-D grid.
  const PopulationCode p = PopulationCode::isotropic({{0.1, 0.5, 0.9}, {0.2, 0.7}}, 0.3);
  const Eigen::Vector2d x(0.4, 0.3);
  const Eigen::VectorXd a = p.encode_dense(x);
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
      EXPECT_LT((densify(s, p.size()) - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.maxCoeff()) << sigma;
      double sum = 0;
      for (double v : s.value) sum += v;
      EXPECT_NEAR(sum, 1.0, 1e-14);
      EXPECT_TRUE(std::is_sorted(s.index.begin(), s.index.end()));
    }
  }
}

TEST(PopulationCode, SparseIsActuallySparseForNarrowTuning) {
  const PopulationCode p = sensory_grid(0.02);
  const SparseActivity s = p.encode(Eigen::Vector3d(0.5, 0.5, 0.5));
  EXPECT_LE(s.nonzeros(), 125u);  // 8 sigma = 0.16 either side: at most 5 neurons per dimension
  EXPECT_GE(s.nonzeros(), 8u);
}

TEST(PopulationCode, FarOutsideInputFiresTheNearestNeuron) {
  const PopulationCode p = sensory_grid(0.02);
  // exp(-(1e3)^2 / 8e-4) underflows to 0 for every neuron in absolute terms.
  const SparseActivity s = p.encode(Eigen::Vector3d(-1e3, 0.55, 1e3));
  // Only neuron 0 along dimension 0 and neuron 9 along dimension 2; along dimension 1 the
  // neuron at 0.55 and its two neighbours (5 sigma away, factor 3.7e-6 > cutoff).
  ASSERT_EQ(s.nonzeros(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(s.index[k], 0 * 100 + (4 + k) * 10 + 9);
  EXPECT_NEAR(s.value[1], 1.0 / (1.0 + 2.0 * std::exp(-12.5)), 1e-15);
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
      EXPECT_LT((densify(p.encode(x), p.size()) - p.encode_dense(x)).cwiseAbs().maxCoeff(), 1e-13);
    }
}

}  // namespace
}  // namespace eyehand::learner
