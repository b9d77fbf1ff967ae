#include "tools/protocols/trajectories.h"

#include <gtest/gtest.h>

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
