// The robot in Bullet: one btMultiBody with a fixed base at the root link, built from
// a RobotModel, stepped at a fixed time step under joint position control.
//
// Building: links joined by fixed joints are merged into one rigid body (masses and
// inertias combined, collision shapes kept), so the solver only sees movable joints;
// link_poses() still reports every link. Collision geometry: URDF <collision> boxes,
// cylinders, spheres, and meshes as convex hulls. The base (root, and everything fixed
// to it: table, pedestal, posts) collides with every body but its direct children; the
// bodies collide with each other except with their parent and grandparent
// (PhysicsOptions::self_collision, self_collision_skip_joints). Gravity along world -z. Joint <dynamics> damping is applied as
// a passive torque; <dynamics> friction and <mimic> are ignored.
//
// Deterministic: the same model, options and call sequence give bit-identical states.
#pragma once

#include "sim/physics_options.h"
#include "sim/robot_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace eyehand::sim {

// Joint state over RobotModel::movable_joints() (model order).
struct JointState {
  double stamp = 0.0;        // simulated time (s)
  Eigen::VectorXd position;  // rad or m
  Eigen::VectorXd velocity;  // rad/s or m/s
  Eigen::VectorXd effort;    // motor torque (N m) or force (N) applied over the last step
};

// A touching or penetrating pair of links: a movable body is named by the first link of
// its rigid body, a part of the fixed base by its own link (table, pedestal, ...).
struct ContactPair {
  int link_a = -1, link_b = -1;  // model link indices
  double penetration = 0.0;      // m, > 0 when the shapes overlap
};

class PhysicsWorld {
 public:
  // Keeps a reference to `model`, which must outlive this object. Throws
  // std::invalid_argument for invalid options, std::runtime_error for a model Bullet
  // cannot take (names the link).
  PhysicsWorld(const RobotModel& model, const PhysicsOptions& options = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const RobotModel& model() const;
  const PhysicsOptions& options() const;
  int dof() const;  // number of movable joints

  // Position targets (rad or m), clamped into the joint limits. The controller's set
  // point moves to a new target at the joint's URDF velocity limit. Throws
  // std::invalid_argument on a wrong size or a non-finite value.
  void set_position_targets(const Eigen::VectorXd& targets);
  const Eigen::VectorXd& position_targets() const;
  // Teleports the joints (clamped into the limits) with zero velocity and makes these
  // positions the targets. Same throws as set_position_targets.
  void set_joint_positions(const Eigen::VectorXd& q);

  void step();       // one physics step of options().time_step
  void step_tick();  // options().substeps_per_tick steps
  double time() const;  // simulated seconds since construction

  JointState joint_state() const;
  // world_T_link for every link, model order, from Bullet's state.
  std::vector<Eigen::Isometry3d> link_poses() const;
  Eigen::Isometry3d link_pose(int link) const;

  // Contacts found in the last step (not updated by set_joint_positions until the next
  // step), each pair once with its deepest point.
  std::vector<ContactPair> contacts() const;
  double max_penetration() const;  // m, 0 when nothing overlaps
  // Whether contacts between two links (model indices) are computed at all: false for
  // links of one rigid body and for pairs the collision filter drops. Throws
  // std::invalid_argument for an index out of range.
  bool collides(int link_a, int link_b) const;

  // The PD gains in use, over movable joints (N m/rad and N m s/rad, or N/m and N s/m).
  const Eigen::VectorXd& position_gains() const;
  const Eigen::VectorXd& velocity_gains() const;
  // Gravity torque of the model's masses at the current state (what compensation adds).
  Eigen::VectorXd gravity_torques() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eyehand::sim
