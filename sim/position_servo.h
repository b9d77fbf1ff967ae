// Joint position control of the plant (physics_world.h): what a servo amplifier does,
// kept apart from the plant so another controller (torque mode, a different servo, a
// hardware-like loop) can drive the same PhysicsWorld.
//
// Per-joint PD gains are set from each joint's inertia I (the diagonal of the joint-space
// mass matrix: everything beyond the joint about its axis, the other joints held) at the
// current posture, rescheduled every control tick: kp = I w^2, kd = 2 zeta I w with
// w = 2 pi control_frequency_hz. Scaling with the inertia gives every joint the same
// bandwidth, light distal links included; the damping is applied implicitly (stable PD),
// so it stays stable at any gain.
#pragma once

#include "sim/physics_world.h"

#include <Eigen/Core>

namespace eyehand::sim {

struct PositionServoOptions {
  double control_frequency_hz = 10.0;  // closed-loop bandwidth (Hz)
  double control_damping_ratio = 1.0;
  // Adds the gravity torque of the model's own masses to the PD torque (before the
  // plant's effort clamp), as an arm's servo controller does, so a held pose does not sag.
  bool gravity_compensation = true;
  // Velocity limits as a servo drive keeps them: the set point the PD follows moves
  // towards the target at the joint's URDF velocity (a profile velocity), and the PD
  // runs as a position loop feeding a velocity loop, the velocity the position error
  // asks for, kp e / kd, clamped to the same limit before kd (demand - qd) makes it a
  // torque (below the limit the plain PD). A joint moving alone stays
  // within its URDF velocity; the servo is one loop per joint, so the reaction torques
  // of others moving at once can push it some per cent past. Joints with URDF velocity
  // 0 are not limited. Keeping targets free of jumps is still the commander's job
  // (rig::JointGroup limits every step).
  bool limit_velocity = true;

  // Throws std::invalid_argument naming the bad field and its value; `time_step` is the
  // plant's (s), which bounds the bandwidth.
  void validate(double time_step) const;
};

class PositionServo {
 public:
  // Holds the plant's current positions (as read back). Throws std::invalid_argument for
  // invalid options.
  explicit PositionServo(const PhysicsWorld& plant, const PositionServoOptions& options = {});

  const PositionServoOptions& options() const { return options_; }

  // Position targets (rad or m) over the plant's movable joints, clamped into the joint
  // limits. Throws std::invalid_argument on a wrong size or a non-finite value.
  void set_targets(const Eigen::VectorXd& targets);
  const Eigen::VectorXd& targets() const { return targets_; }
  // The targets become `q` clamped into the limits: call it with the q the
  // plant was teleported to (set_joint_positions), exactly as given, not as read back
  // (Bullet's single precision would round it). Same throws as set_targets.
  void hold(const Eigen::VectorXd& q);

  // Motor torques for the plant's next step (before its effort clamp); reschedules the
  // gains on the first step of every control tick.
  Eigen::VectorXd torques(const PhysicsWorld& plant);

  // The PD gains in use (N m/rad and N m s/rad, or N/m and N s/m).
  const Eigen::VectorXd& position_gains() const { return kp_; }
  const Eigen::VectorXd& velocity_gains() const { return kd_; }

 private:
  void compute_gains(const PhysicsWorld& plant);

  PositionServoOptions options_;
  Eigen::VectorXd lower_, upper_, damping_, max_velocity_;  // infinite: not limited
  Eigen::VectorXd targets_, set_points_;
  Eigen::VectorXd kp_, kd_;
  Eigen::MatrixXd implicit_pd_;  // M (M + dt D)^-1, see compute_gains()
  double time_step_ = 0.0;
};

// One physics step of `plant` under `servo`, and one control tick
// (options().substeps_per_tick steps).
void step(PhysicsWorld& plant, PositionServo& servo);
void step_tick(PhysicsWorld& plant, PositionServo& servo);

}  // namespace eyehand::sim
