// The first paper's arm motions, as joint-target generators for the two moving joints.
// Pure functions of their config and seed: no rig inside.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <random>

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

// Stage-2 motion (paper, section V.B): around an origin, the joints wander randomly with
// their change from the origin bounded in [-max_offset, max_offset]. Each tick the target
// moves toward a random goal offset at up to `max_speed`; a new goal is drawn when it is
// reached. Offsets are clamped so origin + offset stays inside [lower, upper].
struct Stage2MotionConfig {
  double max_offset = 6.0 * M_PI / 180.0;  // rad
  double max_speed = 15.0 * M_PI / 180.0;  // rad/s
  double tick_s = 0.040;
  void validate() const;
};

class Stage2Motion {
 public:
  Stage2Motion(const Stage2MotionConfig& config, Eigen::Vector2d origin, Eigen::Vector2d lower,
               Eigen::Vector2d upper, std::uint64_t seed);
  Eigen::Vector2d next();  // joint targets (rad)
  const Eigen::Vector2d& origin() const { return origin_; }

 private:
  Eigen::Vector2d draw_goal();
  Stage2MotionConfig config_;
  Eigen::Vector2d origin_, lower_, upper_, offset_{0, 0}, goal_{0, 0};
  std::mt19937_64 rng_;
};

// A point drawn uniformly in the box [lower, upper] (rad), e.g. a stage-2 origin or a
// reaching test's joint pair.
Eigen::Vector2d uniform_in_box(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper,
                               std::mt19937_64& rng);

}  // namespace eyehand::protocols
