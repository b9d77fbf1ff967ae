#include "tools/protocols/trajectories.h"
#include "tools/protocols/require.h"

#include <algorithm>
#include <cmath>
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

const char* stage2_walk_name(Stage2Walk walk) {
  return walk == Stage2Walk::kEvenChanges ? "even" : "straight";
}

Stage2Walk parse_stage2_walk(const std::string& name) {
  if (name == "even") return Stage2Walk::kEvenChanges;
  if (name == "straight") return Stage2Walk::kStraightLines;
  throw std::invalid_argument("stage-2 walk '" + name + "': expected even or straight");
}

void Stage2MotionConfig::validate() const {
  require(max_offset > 0, "stage2 motion: max_offset must be positive");
  require(max_speed > 0, "stage2 motion: max_speed must be positive");
  require(min_speed > 0 && min_speed <= max_speed, "stage2 motion: need 0 < min_speed <= max_speed");
  require(redraw_ticks > 0, "stage2 motion: redraw_ticks must be positive");
  require(tick_s > 0, "stage2 motion: tick_s must be positive");
}

Stage2Motion::Stage2Motion(const Stage2MotionConfig& config, Eigen::Vector2d origin, Eigen::Vector2d lower,
                           Eigen::Vector2d upper, std::uint64_t seed)
    : config_(config), origin_(origin), rng_(seed) {
  config_.validate();
  require(origin.allFinite() && lower.allFinite() && upper.allFinite(), "stage2 motion: origin and range must be finite");
  lo_ = (lower - origin).cwiseMax(-config_.max_offset);
  hi_ = (upper - origin).cwiseMin(config_.max_offset);
  require((lo_.array() < hi_.array()).all(), "stage2 motion: the origin leaves no room inside the joint range");
  if (config_.walk == Stage2Walk::kStraightLines) {
    goal_ = draw_goal();
    return;
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int j = 0; j < 2; ++j) {
    offset_[j] = lo_[j] + unit(rng_) * (hi_[j] - lo_[j]);
    direction_[j] = unit(rng_) < 0.5 ? -1.0 : 1.0;
  }
}

Eigen::Vector2d Stage2Motion::draw_goal() {
  std::uniform_real_distribution<double> offset(-config_.max_offset, config_.max_offset);
  Eigen::Vector2d goal(offset(rng_), offset(rng_));
  return goal.cwiseMax(lo_).cwiseMin(hi_);  // keeps origin + goal inside the joint range
}

Eigen::Vector2d Stage2Motion::next() {
  return config_.walk == Stage2Walk::kEvenChanges ? next_even() : next_straight();
}

Eigen::Vector2d Stage2Motion::next_even() {
  if (tick_ % config_.redraw_ticks == 0) {
    std::uniform_real_distribution<double> speed(config_.min_speed, config_.max_speed);
    for (int j = 0; j < 2; ++j) speed_[j] = speed(rng_);
  }
  ++tick_;
  for (int j = 0; j < 2; ++j) {
    // Reflection as motion on a circle of length 2 * width: u in [0, width] is the change
    // lo + u on the way up, u in (width, 2 * width) the change lo + 2 * width - u on the
    // way down. A step of any length is then one addition and a wrap.
    const double width = hi_[j] - lo_[j];
    const double p = offset_[j] - lo_[j];
    double u = (direction_[j] > 0 ? p : 2 * width - p) + speed_[j] * config_.tick_s;
    u = std::fmod(u, 2 * width);
    const bool down = u > width;
    offset_[j] = lo_[j] + (down ? 2 * width - u : u);
    direction_[j] = down ? -1.0 : 1.0;
  }
  return origin_ + offset_;
}

Eigen::Vector2d Stage2Motion::next_straight() {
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
