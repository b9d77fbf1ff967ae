// The he-study (tools/protocols/he_study.h): HE against uniform on synthetic data whose
// outcome can be reasoned out by hand, the skew and quantisation transforms checked by
// counting, and bad input folders named in the errors.
#include "tools/protocols/he_study.h"

#include "learner/neuron_allocation.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

namespace eyehand::protocols {
namespace {

// i.i.d. samples: sensory (x0, x1, x2) with x0 = u^power, u, x1, x2 uniform on [0, 1];
// motor (u, x1). The first joint is a map of x0 that is steep where the samples crowd
// (near 0) when power > 1.
SampleSet he_synthetic(int n, double power, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  SampleSet s;
  s.sensory_names = {"x0", "x1", "x2"};
  s.motor_names = {"m0", "m1"};
  s.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double u = uniform(rng), x1 = uniform(rng), x2 = uniform(rng);
    s.add(Eigen::Vector3d(std::pow(u, power), x1, x2), Eigen::Vector2d(u, x1), i * 0.01);
  }
  s.shrink();
  return s;
}

// N = 10, eta 0.01, C 10 (the defaults) and the sweep grid's narrowest sigma, 0.02 (a fifth of
// the uniform spacing), the same for both allocations.
learner::HebbianConfig he_fixed_config() {
  learner::HebbianConfig c;
  c.sigma = 0.02;
  return c;
}

// x0 = u^3. Uniform neurons sit at 0.05, 0.15, ...; with sigma = 0.02 a neuron is kept only
// when its 1-D factor is at least exp(-4.5) of the nearest one's (population_code.h), i.e.
// (0.15 - x)^2 - (0.05 - x)^2 <= 9 sigma^2: the neuron at 0.15 is silent for
// x0 < 0.1 - 45 sigma^2 = 0.082, where the x0 factor of the activity is that of the neuron at
// 0.05 alone and the output cannot change with x0 (only with x1, x2, which say nothing of
// m0 = u). Those samples are u < 0.082^(1/3) = 0.434 (43.4 % of them), over which m0 = u spans
// 0.434: whatever the network gives there, its mean square error is at least the variance
// 0.434^2 / 12, so uniform's RMSE on m0 >= sqrt(0.434^3 / 12) = 0.083 (m0's range is 1).
// Histogram equalisation puts its edges at the deciles of x0, (j/10)^3 rounded up to 0.01
// bins (0.01, 0.01, 0.03, 0.07, 0.13, ...): several neurons inside [0, 0.082], so it resolves
// that part of the map and must come in below the floor uniform cannot pass. Read as cells
// of constant output (narrow tuning), HE's cells are 0.1 wide in u but the first, 0.215
// (two edges coincide), so its RMSE would be about sqrt((0.215^3 + 8 * 0.1^3) / 12) = 0.039;
// asked here: below uniform's floor and at least 20 % below uniform, with the interval of
// the difference below zero.
TEST(HeStudy, HistogramEqualisationBeatsUniformOnAStronglySkewedInput) {
  const SampleSet train = he_synthetic(7000, 3.0, 11), test = he_synthetic(2000, 3.0, 12);
  const HeStudyCondition c = run_he_condition(train, test, he_fixed_config(), false, {}, 500, 5);
  const double floor = std::sqrt(std::pow(0.434, 3) / 12.0);
  EXPECT_GE(c.uniform_rmse[0], floor);
  EXPECT_LT(c.he_rmse[0], floor);
  EXPECT_LT(c.he_rmse[0], 0.8 * c.uniform_rmse[0]);
  EXPECT_TRUE(c.difference.hi[0] < 0) << "interval [" << c.difference.lo[0] << ", " << c.difference.hi[0] << "]";
  // m1 = x1 is on an evenly spread input, where both allocations are alike (below).
  EXPECT_NEAR(c.he_rmse[1] / c.uniform_rmse[1], 1.0, 0.15);
}

// x0 uniform: a decile of 7000 uniform samples is within 3 standard errors, 0.018, of j/10,
// and the edge is the upper edge of its 0.01 bin, so HE's centres are the uniform ones within
// 0.03, under a third of a spacing, and the two networks
// are nearly the same function: their RMSEs within 10 % of each other on both joints, and
// the interval of the difference small against the errors themselves.
TEST(HeStudy, OnAnEvenlySpreadInputBothAllocationsAreWithinNoise) {
  const SampleSet train = he_synthetic(7000, 1.0, 21), test = he_synthetic(2000, 1.0, 22);
  std::vector<double> x0(train.sensory.rows());
  for (Eigen::Index i = 0; i < train.sensory.rows(); ++i) x0[i] = train.sensory(i, 0);
  const double lo = *std::min_element(x0.begin(), x0.end()), hi = *std::max_element(x0.begin(), x0.end());
  for (double& v : x0) v = (v - lo) / (hi - lo);
  const std::vector<double> centres = learner::histogram_equalised_centres(x0, 10);
  for (int j = 0; j < 10; ++j) EXPECT_NEAR(centres[j], (j + 0.5) / 10, 0.03) << "centre " << j;
  const HeStudyCondition c = run_he_condition(train, test, he_fixed_config(), false, {}, 500, 5);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(c.he_rmse[j] / c.uniform_rmse[j], 1.0, 0.10) << "joint " << j;
    EXPECT_LT(c.difference.hi[j] - c.difference.lo[j], 0.2 * c.uniform_rmse[j]) << "joint " << j;
  }
}

// Evenly spaced x0 = i / (n - 1): with weights exp(k z) the expected share of draws with z > 1/2
// is (e^k - e^(k/2)) / (e^k - 1); k = ln 9 gives (9 - 3) / 8 = 0.75, k = 0 gives 1/2.
TEST(HeStudy, SkewResampleDrawsWithTheStatedWeights) {
  const int n = 1001;
  SampleSet s;
  s.sensory_names = {"a", "b", "c"};
  s.motor_names = {"m0", "m1"};
  s.reserve(n);
  for (int i = 0; i < n; ++i) s.add(Eigen::Vector3d(-1.0 + 3.0 * i / (n - 1), 7.0, 8.0), Eigen::Vector2d(i, -i), i);
  s.shrink();
  const std::vector<double> w = skew_weights(s, 0, std::log(9.0));
  EXPECT_NEAR(w.back() / w.front(), 9.0, 1e-9);
  EXPECT_NEAR(w[500] / w.front(), 3.0, 1e-9);
  double sum = 0;
  for (double v : w) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  const int draws = 40000;
  for (const auto& [k, expected] : {std::pair{std::log(9.0), 0.75}, std::pair{0.0, 0.5}}) {
    const SampleSet r = skew_resample(s, 0, k, draws, 3);
    ASSERT_EQ(r.size(), draws);
    int upper = 0;
    for (int i = 0; i < draws; ++i) {
      upper += r.sensory(i, 0) > 0.5 ? 1 : 0;  // z > 1/2 is x0 > 0.5
      // Rows stay whole (motor m0 is the index the sensory value came from) and in order.
      EXPECT_DOUBLE_EQ(r.sensory(i, 0), -1.0 + 3.0 * r.motor(i, 0) / (n - 1));
      EXPECT_DOUBLE_EQ(r.motor(i, 1), -r.motor(i, 0));
      if (i > 0) EXPECT_LE(r.stamp_s[i - 1], r.stamp_s[i]);
    }
    const double share = static_cast<double>(upper) / draws;
    const double se = std::sqrt(expected * (1 - expected) / draws);
    EXPECT_NEAR(share, expected, 4 * se) << "k = " << k;
  }
  // Another set weighted over this one's range: x0 = 2 is z = 1, x0 = -1 is z = 0, x0 = 3.5 is
  // z = 1.5, so weights 9, 1 and 27 relative to z = 0 at k = ln 9.
  SampleSet other = s;
  other.sensory(0, 0) = 2.0;
  other.sensory(1, 0) = -1.0;
  other.sensory(2, 0) = 3.5;
  const std::vector<double> wf = skew_weights_for(s, other, 0, std::log(9.0));
  EXPECT_NEAR(wf[0] / wf[1], 9.0, 1e-9);
  EXPECT_NEAR(wf[2] / wf[1], 27.0, 1e-9);
  // The same seed, the same draws.
  EXPECT_EQ(skew_resample(s, 0, 2.0, 100, 9).motor, skew_resample(s, 0, 2.0, 100, 9).motor);
  EXPECT_THROW(skew_weights(s, 1, 1.0), std::invalid_argument);  // no spread
  EXPECT_THROW(skew_weights(s, 3, 1.0), std::invalid_argument);
}

TEST(HeStudy, QuantiseRoundsTheNamedColumnsToTheStep) {
  const double step = kPtuD46StepRad;
  EXPECT_NEAR(step * 180.0 / M_PI * 3600.0, 185.1428, 1e-9);
  SampleSet s;
  s.sensory_names = {"pan", "tilt", "vergence"};
  s.motor_names = {"j0", "j1"};
  s.reserve(4);
  // 2.4 steps -> 2; 2.6 -> 3; -1.6 -> -2; 0.49 -> 0.
  for (double f : {2.4, 2.6, -1.6, 0.49}) s.add(Eigen::Vector3d(f * step, -f * step, f * step), Eigen::Vector2d(f, f), 0);
  s.shrink();
  const SampleSet q = quantise(s, {0, 1}, step);
  const double expected[] = {2, 3, -2, 0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(q.sensory(i, 0), expected[i] * step, 1e-15);
    EXPECT_NEAR(q.sensory(i, 1), -expected[i] * step, 1e-15);
    EXPECT_EQ(q.sensory(i, 2), s.sensory(i, 2));  // vergence untouched
    EXPECT_EQ(q.motor.row(i), s.motor.row(i));
  }
  EXPECT_EQ(quantise(q, {0, 1}, step).sensory, q.sensory);  // rounding twice changes nothing
  EXPECT_THROW(quantise(s, {0}, 0.0), std::invalid_argument);
  EXPECT_THROW(quantise(s, {5}, step), std::invalid_argument);
}

void he_write_file(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string he_load_error(const std::filesystem::path& dir) {
  try {
    load_study_samples(dir);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(HeStudy, BadInputErrorsNameTheFile) {
  const testing::TempDir tmp("he_study");
  const std::string header = "stamp_s,group,pan_rad,tilt_rad,vergence_rad,joint0_rad,joint1_rad\n";
  const auto dir = tmp.path() / "run";
  EXPECT_NE(he_load_error(tmp.path() / "absent").find((tmp.path() / "absent").string()), std::string::npos);
  EXPECT_NE(he_load_error(tmp.path() / "absent").find("no such folder"), std::string::npos);
  std::filesystem::create_directories(dir);
  EXPECT_NE(he_load_error(dir).find((dir / "stage1" / "train_raw.csv").string()), std::string::npos);
  he_write_file(dir / "stage1" / "train_raw.csv", header + "0,0,0.1,0.2,0.3,0.4,0.5\n0.1,0,0.2,0.2,0.3,0.4,0.5\n");
  EXPECT_NE(he_load_error(dir).find((dir / "stage1" / "test_raw.csv").string()), std::string::npos);
  he_write_file(dir / "stage1" / "test_raw.csv", "stamp_s,pan_rad\n0,1\n");
  const std::string wrong_header = he_load_error(dir);
  EXPECT_NE(wrong_header.find((dir / "stage1" / "test_raw.csv").string()), std::string::npos);
  EXPECT_NE(wrong_header.find("header"), std::string::npos);
  he_write_file(dir / "stage1" / "test_raw.csv", header + "0,0,0.1,0.2,0.3,0.4,0.5\n0,0,0.1,zero,0.3,0.4,0.5\n");
  const std::string bad_number = he_load_error(dir);
  EXPECT_NE(bad_number.find((dir / "stage1" / "test_raw.csv").string() + ": line 3, column tilt_rad"), std::string::npos)
      << bad_number;
  he_write_file(dir / "stage1" / "test_raw.csv", header + "0,0,0.1,0.2\n");
  EXPECT_NE(he_load_error(dir).find("line 2 has 4 fields"), std::string::npos) << he_load_error(dir);
  he_write_file(dir / "stage1" / "test_raw.csv", header);
  EXPECT_NE(he_load_error(dir).find("no samples"), std::string::npos);
  he_write_file(dir / "stage1" / "test_raw.csv", header + "0,0,0.1,0.2,0.3,0.4,0.5\n");
  EXPECT_EQ(he_load_error(dir), "");
  he_write_file(dir / "stage1" / "train_as_read_raw.csv", header + "0,0,0.1,0.2,0.3,0.4,0.5\n");
  EXPECT_NE(he_load_error(dir).find((dir / "stage1" / "train_as_read_raw.csv").string()), std::string::npos);
  const StudySamples ok = [&] {
    he_write_file(dir / "stage1" / "train_as_read_raw.csv", header + "0,0,0.1,0.2,0.3,0.4,0.5\n0.1,0,0.2,0.2,0.3,0.4,0.5\n");
    return load_study_samples(dir);
  }();
  EXPECT_EQ(ok.label, "run");
  EXPECT_EQ(ok.train.size(), 2);
  EXPECT_DOUBLE_EQ(ok.train.sensory(1, 0), 0.2);
  EXPECT_DOUBLE_EQ(ok.train.motor(1, 1), 0.5);
  ASSERT_TRUE(ok.train_as_read.has_value());
}

}  // namespace
}  // namespace eyehand::protocols
