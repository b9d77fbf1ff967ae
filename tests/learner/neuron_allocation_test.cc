#include "learner/neuron_allocation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace eyehand::learner {
namespace {

constexpr int kN = 10;
constexpr double kBin = 1.0 / (kBinsPerNeuron * kN);

// Empirical quantile q of sorted data (lower), independent of the binning.
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * v.size())) - 1);
  return v[i];
}

TEST(UniformCentres, AreEvenlySpacedCellMiddles) {
  const auto c = uniform_centres(4);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0], 0.125);
  EXPECT_DOUBLE_EQ(c[3], 0.875);
  EXPECT_THROW(uniform_centres(0), std::invalid_argument);
}

TEST(HistogramEqualise, UniformDataGivesNearlyUniformCentres) {
  std::vector<double> x;
  for (int i = 0; i < 10000; ++i) x.push_back((i + 0.5) / 10000.0);  // exactly 100 per bin
  const Equalisation eq = histogram_equalise(x, kN);
  ASSERT_EQ(eq.edges.size(), kN + 1u);
  ASSERT_EQ(eq.bin_counts.size(), std::size_t(kBinsPerNeuron * kN));
  const auto u = uniform_centres(kN);
  for (int j = 0; j < kN; ++j) EXPECT_NEAR(eq.centres[j], u[j], 1e-12) << j;
  EXPECT_DOUBLE_EQ(eq.edges[0], 0.0);
  EXPECT_DOUBLE_EQ(eq.edges[kN], 1.0);

  // Random uniform data: within two bins.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> r(20000);
  for (double& v : r) v = U(rng);
  const auto c = histogram_equalised_centres(r, kN);
  for (int j = 0; j < kN; ++j) EXPECT_NEAR(c[j], u[j], 2 * kBin) << j;
}

TEST(HistogramEqualise, SkewedDataPutsCentresWhereDataIsDenseAndEdgesAtQuantiles) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> cube(20000);
  for (double& v : cube) v = std::pow(U(rng), 3.0);  // dense near 0
  const Equalisation eq = histogram_equalise(cube, kN);
  // More centres in the dense half: x^3 < 0.5 for u < 0.79, so ~8 of 10 neurons below 0.5.
  const auto below = std::count_if(eq.centres.begin(), eq.centres.end(), [](double c) { return c < 0.5; });
  EXPECT_GE(below, 7);
  // Edges at the j/N quantiles (analytic: (j/N)^3) within one bin width (the edge is the upper
  // edge of the bin where the quantile falls).
  for (int j = 1; j < kN; ++j) {
    EXPECT_NEAR(eq.edges[j], quantile(cube, double(j) / kN), kBin + 1e-12) << j;
    EXPECT_NEAR(eq.edges[j], std::pow(double(j) / kN, 3.0), kBin + 0.01) << j;
  }

  std::normal_distribution<double> G(0.3, 0.08);
  std::vector<double> normal;
  while (normal.size() < 20000) {
    const double v = G(rng);
    if (v >= 0.0 && v <= 1.0) normal.push_back(v);
  }
  const Equalisation eg = histogram_equalise(normal, kN);
  const auto near_mode = std::count_if(eg.centres.begin(), eg.centres.end(), [](double c) { return std::abs(c - 0.3) < 0.1; });
  EXPECT_GE(near_mode, 6);  // +-1.25 sigma holds ~79 % of the mass
  for (int j = 1; j < kN; ++j) EXPECT_NEAR(eg.edges[j], quantile(normal, double(j) / kN), kBin + 1e-12) << j;
}

TEST(HistogramEqualise, AllSamplesInOneBinGiveCoincidingEdges) {
  const std::vector<double> x(50, 0.423);  // bin 42, upper edge 0.43
  const Equalisation eq = histogram_equalise(x, kN);
  EXPECT_DOUBLE_EQ(eq.edges[0], 0.0);
  for (int j = 1; j <= kN; ++j) EXPECT_DOUBLE_EQ(eq.edges[j], 0.43) << j;
  EXPECT_DOUBLE_EQ(eq.centres[0], 0.215);
  for (int j = 1; j < kN; ++j) EXPECT_DOUBLE_EQ(eq.centres[j], 0.43);
  EXPECT_EQ(eq.bin_counts[42], 50);
  EXPECT_EQ(eq.total, 50);
}

TEST(HistogramEqualise, EmptyBinsAndFewSamples) {
  // Two clusters with empty bins between: half at 0.05, half at 0.95.
  std::vector<double> x;
  for (int i = 0; i < 100; ++i) x.push_back(i % 2 ? 0.951 : 0.051);
  const Equalisation eq = histogram_equalise(x, kN);
  for (int j = 1; j <= 5; ++j) EXPECT_DOUBLE_EQ(eq.edges[j], 0.06) << j;  // cdf reaches 0.5 in bin 5
  for (int j = 6; j <= kN; ++j) EXPECT_DOUBLE_EQ(eq.edges[j], 0.96) << j;
  EXPECT_TRUE(std::is_sorted(eq.centres.begin(), eq.centres.end()));

  // Fewer samples than neurons: still N centres, non-decreasing, and e(N) at the last sample's bin.
  const Equalisation few = histogram_equalise({0.0, 0.5, 1.0}, kN);
  ASSERT_EQ(few.centres.size(), std::size_t(kN));
  EXPECT_TRUE(std::is_sorted(few.edges.begin(), few.edges.end()));
  EXPECT_DOUBLE_EQ(few.edges[kN], 1.0);  // 1.0 counts in the last bin
  EXPECT_DOUBLE_EQ(few.edges[1], kBin);   // cdf(0) = 1/3 >= 1/10
}

TEST(HistogramEqualise, RejectsOrClampsOutOfRangeSamples) {
  EXPECT_NO_THROW(histogram_equalise({-1e-12, 1.0 + 1e-12}, kN));  // scaler rounding: clamped
  try {
    histogram_equalise({0.2, 1.5}, kN);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(histogram_equalise({0.2, std::nan("")}, kN), std::invalid_argument);
  EXPECT_THROW(histogram_equalise({}, kN), std::invalid_argument);
  EXPECT_THROW(histogram_equalise({0.5}, 0), std::invalid_argument);
}

TEST(HistogramEqualise, EqualisedCoordinateFlattensTheHistogram) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> x(20000);
  for (double& v : x) v = std::pow(U(rng), 2.0);
  const Equalisation eq = histogram_equalise(x, kN);
  std::vector<double> y;
  for (double v : x) y.push_back(equalised_coordinate(eq, v));
  const auto after = histogram_01(y, kN);
  for (int j = 0; j < kN; ++j) EXPECT_NEAR(after[j], 2000, 400) << j;  // before: 6325 in the first tenth
  const auto before = histogram_01(x, kN);
  EXPECT_GT(before[0], 6000);
}

TEST(Allocation, NamesRoundTripAndUnknownNamesThrow) {
  EXPECT_EQ(allocation_from_string(to_string(Allocation::histogram_equalised)), Allocation::histogram_equalised);
  EXPECT_EQ(allocation_from_string("uniform"), Allocation::uniform);
  EXPECT_THROW(allocation_from_string("equalised"), std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::learner
