// For tests that drive the plant's servo directly: what rig::JointGroup does for every
// backend, which the servo no longer does itself. The set point moves toward the goal
// by at most each joint's URDF velocity x one tick per tick, and the servo gets it
// whole, as the rig's simulated backend does.
#pragma once

#include "sim/physics_world.h"
#include "sim/position_servo.h"

#include <Eigen/Core>

namespace eyehand::sim::testing {

class SteppedGoal {
 public:
  SteppedGoal(const PhysicsWorld& world, const PositionServo& servo)
      : lower_(world.lower_limits()),
        upper_(world.upper_limits()),
        step_(world.velocity_limits() * world.options().tick()),  // infinite where the URDF gives none
        setpoint_(servo.targets()),
        goal_(setpoint_) {}

  void set(const Eigen::VectorXd& goal) { goal_ = goal.cwiseMax(lower_).cwiseMin(upper_); }
  // The next tick's set point, handed to the servo (the caller steps the plant).
  void next(PositionServo& servo) {
    setpoint_ += (goal_ - setpoint_).cwiseMax(-step_).cwiseMin(step_);
    servo.set_targets(setpoint_);
  }
  // next(), then one control tick of the plant.
  void tick(PhysicsWorld& world, PositionServo& servo) {
    next(servo);
    step_tick(world, servo);
  }

 private:
  Eigen::VectorXd lower_, upper_, step_, setpoint_, goal_;
};

}  // namespace eyehand::sim::testing
