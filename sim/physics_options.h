// Settings of the Bullet physics world (physics_world.h).
#pragma once

namespace eyehand::sim {

// Which parts of the robot collide with each other. The fixed base is the root link and
// everything fixed to it (eyehand's rig: the table, the column, the head post).
enum class SelfCollision {
  kNone,              // no contact between any two parts of the robot (PyBullet's default)
  kBase,              // the fixed base against every moving body but its direct children
  kAdjacentExcluded,  // kBase, and bodies against each other except within
                      // self_collision_skip_joints movable joints up the tree
  kAll,               // every pair except two bodies joined by a joint (MuJoCo's rule)
};

struct PhysicsOptions {
  // One physics step (s). 4 ms with 10 substeps makes the 40 ms (25 Hz) control tick.
  double time_step = 0.004;
  int substeps_per_tick = 10;  // physics steps per control tick
  double gravity = -9.81;      // m/s^2 along the world z axis

  int solver_iterations = 10;         // Bullet constraint solver iterations per step
  // With kAdjacentExcluded a body does not collide with its ancestors up to
  // self_collision_skip_joints movable joints up the tree (1: the parent only; 2: the
  // grandparent too). Whatever the mode, two shapes that overlap at the first step's
  // pose are excluded (PhysicsWorld::excluded_overlaps).
  SelfCollision self_collision = SelfCollision::kAdjacentExcluded;
  int self_collision_skip_joints = 2;
  bool joint_limit_constraints = true;  // hard limits as btMultiBodyJointLimitConstraint
  double collision_margin = 0.004;    // m, Bullet collision margin of every shape

  // A movable body without mass (no <inertial>, or mass 0) gets this mass (kg) and this
  // principal inertia (kg m^2); principal inertias of every body are raised to at least it.
  double min_body_mass = 1e-3;
  double min_body_inertia = 1e-6;

  // The floor: a collision plane at z = 0 (where the renderer draws its ground). Bullet
  // gives a contact the product of its two surfaces' coefficients; the robot's links
  // have friction 0.5 and restitution 0 (Bullet's defaults), so the floor's restitution
  // acts on bouncy scene bodies only.
  bool floor = true;
  double floor_friction = 1.0;     // in [0, 10]
  double floor_restitution = 0.0;  // in [0, 1]
  // true: the root link is welded to the world at the model's world_T_root; false: it is
  // a free body (six more degrees of freedom, not in any joint vector) that stands, falls
  // or is pushed as its contacts make it.
  bool fixed_base = true;

  // The watchdog, checked after every step: a joint position or velocity that is not
  // finite, a joint further than `watchdog_limit_margin` (rad or m) past a limit, or
  // faster than `watchdog_velocity_cap` (rad/s or m/s) stops the simulation with
  // PhysicsDiverged naming the joint, instead of carrying on with garbage. With
  // `watchdog_velocity_factor` > 0 a joint is also stopped above that many times its
  // URDF velocity limit: off by default, because a URDF velocity limit is the motor's,
  // and falls and contacts exceed it (light distal links in torque mode spin at tens of
  // rad/s under the explicit URDF damping); a diverged simulation runs at hundreds.
  bool watchdog = true;
  double watchdog_limit_margin = 0.1;
  double watchdog_velocity_cap = 100.0;
  double watchdog_velocity_factor = 0.0;

  double tick() const { return time_step * substeps_per_tick; }  // s
  // Throws std::invalid_argument naming the bad field and its value.
  void validate() const;
};

}  // namespace eyehand::sim
