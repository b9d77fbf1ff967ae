#include "tools/protocols/trajectories.h"
#include "tools/protocols/require.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace eyehand::protocols {
void Stage1MotionConfig::validate() const {
  require(lower.allFinite() && upper.allFinite() && (lower.array() < upper.array()).all(),
          "stage1 motion: lower must be below upper for both joints");
  require(speed0 > 0, "stage1 motion: speed0 must be positive, got " + std::to_string(speed0));
  require(min_speed1 > 0 && min_speed1 <= max_speed1,
          "stage1 motion: need 0 < min_speed1 <= max_speed1");
  require(redraw_ticks > 0, "stage1 motion: redraw_ticks must be positive");
  require(tick_s > 0, "stage1 motion: tick_s must be positive");
}

Stage1Motion::Stage1Motion(const Stage1MotionConfig& config, Eigen::Vector2d start, std::uint64_t seed)
    : config_(config), q_(start), rng_(seed) {
  config_.validate();
  q_ = q_.cwiseMax(config_.lower).cwiseMin(config_.upper);
  speed1_ = std::uniform_real_distribution<double>(config_.min_speed1, config_.max_speed1)(rng_);
}

Eigen::Vector2d Stage1Motion::next() {
  if (tick_ > 0 && tick_ % config_.redraw_ticks == 0)
    speed1_ = std::uniform_real_distribution<double>(config_.min_speed1, config_.max_speed1)(rng_);
  ++tick_;
  const Eigen::Vector2d speed(config_.speed0, speed1_);
  for (int j = 0; j < 2; ++j) {
    q_[j] += direction_[j] * speed[j] * config_.tick_s;
    if (q_[j] > config_.upper[j]) {  // reflect at the bound and reverse
      q_[j] = 2 * config_.upper[j] - q_[j];
      direction_[j] = -1;
    } else if (q_[j] < config_.lower[j]) {
      q_[j] = 2 * config_.lower[j] - q_[j];
      direction_[j] = 1;
    }
  }
  return q_;
}

void Stage2MotionConfig::validate() const {
  require(max_offset > 0, "stage2 motion: max_offset must be positive");
  require(max_speed > 0, "stage2 motion: max_speed must be positive");
  require(tick_s > 0, "stage2 motion: tick_s must be positive");
}

Stage2Motion::Stage2Motion(const Stage2MotionConfig& config, Eigen::Vector2d origin, Eigen::Vector2d lower,
                           Eigen::Vector2d upper, std::uint64_t seed)
    : config_(config), origin_(origin), lower_(lower), upper_(upper), rng_(seed) {
  config_.validate();
  goal_ = draw_goal();
}

Eigen::Vector2d Stage2Motion::draw_goal() {
  std::uniform_real_distribution<double> offset(-config_.max_offset, config_.max_offset);
  Eigen::Vector2d goal(offset(rng_), offset(rng_));
  // Keep origin + goal inside the joint range.
  return (origin_ + goal).cwiseMax(lower_).cwiseMin(upper_) - origin_;
}

Eigen::Vector2d Stage2Motion::next() {
  const double max_step = config_.max_speed * config_.tick_s;
  const Eigen::Vector2d to_goal = goal_ - offset_;
  if (to_goal.norm() <= max_step) {
    offset_ = goal_;
    goal_ = draw_goal();
  } else {
    offset_ += to_goal * (max_step / to_goal.norm());
  }
  return origin_ + offset_;
}

Eigen::Vector2d uniform_in_box(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper,
                               std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double a = unit(rng);
  const double b = unit(rng);
  return {lower[0] + a * (upper[0] - lower[0]), lower[1] + b * (upper[1] - lower[1])};
}

}  // namespace eyehand::protocols
