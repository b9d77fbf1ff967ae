#include "sim/position_servo.h"
#include "model/core/field_check.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace eyehand::sim {
void PositionServoOptions::validate(double time_step) const {
  const FieldCheck require("PositionServoOptions");
  require(std::isfinite(control_frequency_hz) && control_frequency_hz > 0, "control_frequency_hz",
          control_frequency_hz, "must be positive");
  // Explicit PD is stable while w*dt stays well below 2; keep a wide margin.
  require(2 * M_PI * control_frequency_hz * time_step < 0.5, "control_frequency_hz", control_frequency_hz,
          "too high for the time step (need 2 pi f dt < 0.5)");
  require(std::isfinite(control_damping_ratio) && control_damping_ratio >= 0 && control_damping_ratio <= 4,
          "control_damping_ratio", control_damping_ratio, "must be in [0, 4]");
}

PositionServo::PositionServo(const PhysicsWorld& plant, const PositionServoOptions& options)
    : options_(options),
      lower_(plant.lower_limits()),
      upper_(plant.upper_limits()),
      damping_(plant.joint_damping()),
      time_step_(plant.options().time_step) {
  options_.validate(time_step_);
  max_velocity_ = plant.velocity_limits();  // infinite where the URDF states none
  if (!options_.limit_velocity) max_velocity_.setConstant(std::numeric_limits<double>::infinity());
  hold(plant.joint_state().position);
  compute_gains(plant);
}

void PositionServo::set_targets(const Eigen::VectorXd& targets) {
  if (targets.size() != lower_.size()) {
    throw std::invalid_argument("PositionServo::set_targets: got " + std::to_string(targets.size()) +
                                " values for " + std::to_string(lower_.size()) + " movable joints");
  }
  for (Eigen::Index i = 0; i < targets.size(); ++i) {
    if (!std::isfinite(targets[i])) {
      throw std::invalid_argument("PositionServo::set_targets: value " + std::to_string(i) + " is not finite");
    }
  }
  targets_ = targets.cwiseMax(lower_).cwiseMin(upper_);
}

void PositionServo::hold(const Eigen::VectorXd& q) {
  set_targets(q);
  set_points_ = targets_;
}

void PositionServo::compute_gains(const PhysicsWorld& plant) {
  // Each joint's gains scale with its own diagonal entry M_ii: the inertia of everything
  // beyond the joint about its axis with the other joints held, which is what a servoed
  // joint moves. The effective inertia 1 / (M^-1)_ii (the rest of the chain free) is not:
  // it collapses when two roll axes line up (arm_joint_1 and arm_joint_3 with the
  // shoulder near 0), because the light link between them alone can counter-rotate;
  // gains that small leave the two joints' common mode (the whole distal arm turning)
  // a slow, barely damped oscillation at a fraction of control_frequency_hz. With M_ii
  // the common mode stays near the design frequency and the relative mode is stiffer
  // and overdamped, which the implicit damping below keeps stable.
  const Eigen::MatrixXd mass_matrix = plant.mass_matrix();
  const Eigen::VectorXd inertia = mass_matrix.diagonal();
  const double w = 2 * M_PI * options_.control_frequency_hz;
  kp_ = inertia * w * w;
  kd_ = inertia * 2 * options_.control_damping_ratio * w;
  // Stable PD (Tan, Liu and Turk 2011): the PD force is evaluated at the state one step
  // ahead, with the acceleration predicted through M, which makes the damping implicit:
  //   tau = M (M + dt D)^-1 (Kp (target - q - dt qd) - D qd),  D = Kd + URDF damping.
  // Explicit damping on a coupled chain with light distal links oscillates at the step
  // frequency once D dt / I_eff nears 2 (the URDF damping alone does that on a light
  // wrist); this stays stable at any gain.
  Eigen::MatrixXd damped = mass_matrix;
  damped.diagonal() += time_step_ * (kd_ + damping_);
  implicit_pd_ = damped.ldlt().solve(mass_matrix).transpose();
}

Eigen::VectorXd PositionServo::torques(const PhysicsWorld& plant) {
  // Gains follow the posture: rescheduled at the start of every control tick.
  if (plant.steps() % plant.options().substeps_per_tick == 0) compute_gains(plant);
  Eigen::VectorXd gravity;
  if (options_.gravity_compensation) gravity = plant.gravity_torques();
  const JointState state = plant.joint_state();
  const Eigen::Index dof = targets_.size();
  const double dt = time_step_;
  Eigen::VectorXd pd(dof);
  for (Eigen::Index i = 0; i < dof; ++i) {
    set_points_[i] += std::clamp(targets_[i] - set_points_[i], -max_velocity_[i] * dt, max_velocity_[i] * dt);
    const double q = state.position[i], velocity = state.velocity[i];
    // Damping on the measured velocity alone: a target step gives no derivative kick.
    // Written as the velocity loop, kp e - D v = D (kp e / D - v), with the demand
    // kp e / D clamped to the velocity limit.
    const double damping = kd_[i] + damping_[i];
    const double stiffness = kp_[i] * (set_points_[i] - q - dt * velocity);
    if (!(damping > 0)) {  // control_damping_ratio 0 on an undamped joint: no velocity loop
      pd[i] = stiffness;
      continue;
    }
    pd[i] = damping * (std::clamp(stiffness / damping, -max_velocity_[i], max_velocity_[i]) - velocity);
  }
  // Motor torque = the implicit total minus the passive damping the joint gets anyway.
  Eigen::VectorXd tau = implicit_pd_ * pd + damping_.cwiseProduct(state.velocity);
  if (options_.gravity_compensation) tau += gravity;
  return tau;
}

void step(PhysicsWorld& plant, PositionServo& servo) {
  plant.set_joint_torques(servo.torques(plant));
  plant.step();
}

void step_tick(PhysicsWorld& plant, PositionServo& servo) {
  for (int k = 0; k < plant.options().substeps_per_tick; ++k) step(plant, servo);
}

}  // namespace eyehand::sim
