#include "tools/protocols/trajectories.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace eyehand::protocols {
namespace {

TEST(Stage1Motion, StaysInBoundsReversesAndCoversTheRange) {
  Stage1MotionConfig config;
  Stage1Motion motion(config, config.lower, 7);
  Eigen::Vector2d seen_min = config.upper, seen_max = config.lower;
  int reversals0 = 0;
  double previous0 = config.lower[0], previous_step0 = 1;
  for (int t = 0; t < 7000; ++t) {
    const Eigen::Vector2d q = motion.next();
    ASSERT_TRUE((q.array() >= config.lower.array() - 1e-12).all());
    ASSERT_TRUE((q.array() <= config.upper.array() + 1e-12).all());
    const double step0 = q[0] - previous0;
    // joint 0 moves at constant speed except at a reflection
    if (step0 * previous_step0 < 0) ++reversals0;
    else EXPECT_NEAR(std::abs(step0), config.speed0 * config.tick_s, 1e-12);
    previous0 = q[0];
    previous_step0 = step0;
    seen_min = seen_min.cwiseMin(q);
    seen_max = seen_max.cwiseMax(q);
  }
  // 280 s at 5 deg/s over a 70 deg range: 20 sweeps.
  EXPECT_NEAR(reversals0, 20, 1);
  EXPECT_LT((seen_min - config.lower).norm(), 0.01);
  EXPECT_LT((seen_max - config.upper).norm(), 0.01);
}

TEST(Stage1Motion, SameSeedSameTrajectoryOtherSeedDiffers) {
  Stage1MotionConfig config;
  Stage1Motion a(config, config.lower, 3), b(config, config.lower, 3), c(config, config.lower, 4);
  bool differs = false;
  for (int t = 0; t < 500; ++t) {
    const Eigen::Vector2d qa = a.next(), qb = b.next(), qc = c.next();
    ASSERT_EQ(qa, qb);
    differs |= qa != qc;
  }
  EXPECT_TRUE(differs);
}

TEST(Stage2Motion, OffsetsStayWithinBoundAndRange) {
  Stage2MotionConfig config;
  const Eigen::Vector2d lower(-0.7, 0.8), upper(0.5, 1.6), origin(0.48, 1.0);
  Stage2Motion motion(config, origin, lower, upper, 11);
  double largest = 0;
  for (int t = 0; t < 2000; ++t) {
    const Eigen::Vector2d q = motion.next();
    const Eigen::Vector2d offset = q - origin;
    ASSERT_LE(offset.cwiseAbs().maxCoeff(), config.max_offset + 1e-12);
    ASSERT_TRUE((q.array() <= upper.array() + 1e-12).all());
    largest = std::max(largest, offset.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 0.8 * config.max_offset);
}

// The share of |change| below `small` and the largest gap between the empirical CDF of
// one joint's changes and the uniform CDF on [lo, hi] (a Kolmogorov-Smirnov statistic).
struct Spread {
  double below_half_degree = 0, ks = 0;
};
Spread spread_of(Stage2Walk walk, int joint, double lo, double hi) {
  Stage2MotionConfig config;
  config.walk = walk;
  const Eigen::Vector2d origin(0.0, 1.2), lower = origin.array() - 1.0, upper = origin.array() + 1.0;
  std::vector<double> changes;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {  // 200 origins' walks, 100 ticks each
    Stage2Motion motion(config, origin, lower, upper, seed);
    for (int t = 0; t < 100; ++t) changes.push_back((motion.next() - origin)[joint]);
  }
  std::sort(changes.begin(), changes.end());
  Spread s;
  const double n = static_cast<double>(changes.size());
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const double cdf = (changes[i] - lo) / (hi - lo);
    s.ks = std::max({s.ks, std::abs(cdf - i / n), std::abs(cdf - (i + 1) / n)});
    if (std::abs(changes[i]) < 0.5 * M_PI / 180) s.below_half_degree += 1 / n;
  }
  return s;
}

TEST(Stage2Motion, TheEvenWalkSpreadsChangesEvenlyOverTheBound) {
  const double bound = Stage2MotionConfig{}.max_offset;
  for (int joint = 0; joint < 2; ++joint) {
    const Spread even = spread_of(Stage2Walk::kEvenChanges, joint, -bound, bound);
    // 20,000 changes of 200 walks: correlated within a walk, so a looser bound than the
    // independent samples' 1 % critical value (0.0115); a walk that piles changes up fails it.
    EXPECT_LT(even.ks, 0.04) << "joint " << joint;
    EXPECT_NEAR(even.below_half_degree, 0.5 / 6.0, 0.02) << "joint " << joint;  // 8.3 % for an even spread
    const Spread straight = spread_of(Stage2Walk::kStraightLines, joint, -bound, bound);
    EXPECT_GT(straight.ks, 0.06) << "joint " << joint;
    EXPECT_GT(straight.below_half_degree, 0.1) << "joint " << joint;
  }
}

TEST(Stage2Motion, TheEvenWalkStaysInsideTheJointRangeNearABound) {
  Stage2MotionConfig config;
  const Eigen::Vector2d lower(-0.7, 0.8), upper(0.5, 1.6), origin(0.48, 0.81);  // 1.1 / 0.6 deg from upper / lower
  Stage2Motion motion(config, origin, lower, upper, 5);
  double top = -1, bottom = 1;
  for (int t = 0; t < 5000; ++t) {
    const Eigen::Vector2d q = motion.next();
    ASSERT_TRUE((q.array() <= upper.array() + 1e-12).all() && (q.array() >= lower.array() - 1e-12).all());
    ASSERT_LE((q - origin).cwiseAbs().maxCoeff(), config.max_offset + 1e-12);
    top = std::max(top, q[0] - origin[0]);
    bottom = std::min(bottom, q[1] - origin[1]);
  }
  EXPECT_NEAR(top, upper[0] - origin[0], 0.002);      // reaches the joint's bound, not the walk's
  EXPECT_NEAR(bottom, lower[1] - origin[1], 0.002);
}

TEST(Stage2Motion, WalkNamesParseAndABadOneIsNamed) {
  EXPECT_EQ(parse_stage2_walk("even"), Stage2Walk::kEvenChanges);
  EXPECT_EQ(parse_stage2_walk(stage2_walk_name(Stage2Walk::kStraightLines)), Stage2Walk::kStraightLines);
  try {
    parse_stage2_walk("zigzag");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zigzag"), std::string::npos);
  }
}

TEST(MotionConfig, ValidationNamesTheField) {
  Stage1MotionConfig config;
  config.speed0 = -1;
  try {
    config.validate();
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed0"), std::string::npos);
  }
}

}  // namespace
}  // namespace eyehand::protocols
