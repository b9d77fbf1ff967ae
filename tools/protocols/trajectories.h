// The first paper's arm motions, as joint-target generators for the two moving joints.
// Pure functions of their config and seed: no rig inside.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <string>

namespace eyehand::protocols {

// Stage-1 training motion (paper, section V.A): joint 0 moves at constant speed, joint 1
// at a random speed, each reversing at its bound. Joint 1's speed magnitude is redrawn
// uniformly in [min_speed1, max_speed1] every `redraw_ticks` ticks (the paper does not say
// how often; once a second keeps the motion smooth enough for fixation to follow).
struct Stage1MotionConfig {
  Eigen::Vector2d lower{-40.0 * M_PI / 180.0, 45.0 * M_PI / 180.0};  // rad
  Eigen::Vector2d upper{30.0 * M_PI / 180.0, 95.0 * M_PI / 180.0};   // rad
  double speed0 = 5.0 * M_PI / 180.0;                                 // rad/s
  double min_speed1 = 1.0 * M_PI / 180.0;                             // rad/s
  double max_speed1 = 8.0 * M_PI / 180.0;                             // rad/s
  int redraw_ticks = 25;
  double tick_s = 0.040;
  void validate() const;  // throws std::invalid_argument naming the field
};

class Stage1Motion {
 public:
  Stage1Motion(const Stage1MotionConfig& config, Eigen::Vector2d start, std::uint64_t seed);
  // Advances one tick and returns the new joint targets (rad).
  Eigen::Vector2d next();
  const Eigen::Vector2d& current() const { return q_; }

 private:
  Stage1MotionConfig config_;
  Eigen::Vector2d q_, direction_{1.0, 1.0};
  double speed1_;
  int tick_ = 0;
  std::mt19937_64 rng_;
};

// Stage-2 motion (paper, section V.B): around an origin, the arm moves randomly with its
// change from the origin bounded in [-max_offset, max_offset] per joint (clamped further
// so origin + change stays inside [lower, upper]). Two walks:
//   - kEvenChanges (the default): each joint bounces between its bounds at a speed drawn
//     uniformly in [min_speed, max_speed] every `redraw_ticks` ticks, starting at a change
//     drawn uniformly between its bounds in a random direction. A uniform start stays
//     uniform under reflection at constant speed, so the changes are spread evenly over
//     the bounds, as the paper's "randomly within +-6 deg" with evenly allocated arm
//     neurons implies.
//   - kStraightLines: the target moves toward a random goal change at up to `max_speed`
//     along the straight line from the origin, a new goal drawn when it is reached. Its
//     changes pile up near zero (the walk starts at the origin and crosses the middle).
enum class Stage2Walk { kEvenChanges, kStraightLines };
const char* stage2_walk_name(Stage2Walk walk);        // "even", "straight"
Stage2Walk parse_stage2_walk(const std::string& name);  // throws std::invalid_argument naming it

struct Stage2MotionConfig {
  Stage2Walk walk = Stage2Walk::kEvenChanges;
  double max_offset = 6.0 * M_PI / 180.0;  // rad
  double max_speed = 15.0 * M_PI / 180.0;  // rad/s: along the line, or each joint's fastest
  double min_speed = 3.0 * M_PI / 180.0;   // rad/s: each joint's slowest (kEvenChanges)
  int redraw_ticks = 25;                   // ticks between speed draws (kEvenChanges)
  double tick_s = 0.040;
  void validate() const;
};

class Stage2Motion {
 public:
  Stage2Motion(const Stage2MotionConfig& config, Eigen::Vector2d origin, Eigen::Vector2d lower,
               Eigen::Vector2d upper, std::uint64_t seed);
  Eigen::Vector2d next();  // joint targets (rad)
  // Where the walk stands before the first next(): the origin for kStraightLines, the
  // drawn start for kEvenChanges (the arm goes there before the first sample).
  Eigen::Vector2d current() const { return origin_ + offset_; }
  const Eigen::Vector2d& origin() const { return origin_; }

 private:
  Eigen::Vector2d draw_goal();
  Eigen::Vector2d next_even();
  Eigen::Vector2d next_straight();
  Stage2MotionConfig config_;
  Eigen::Vector2d origin_, lo_, hi_;  // the changes' bounds per joint
  Eigen::Vector2d offset_{0, 0}, goal_{0, 0}, direction_{1, 1}, speed_{0, 0};
  int tick_ = 0;
  std::mt19937_64 rng_;
};

// A point drawn uniformly in the box [lower, upper] (rad), e.g. a stage-2 origin or a
// reaching test's joint pair.
Eigen::Vector2d uniform_in_box(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper,
                               std::mt19937_64& rng);

}  // namespace eyehand::protocols
