// The robot in Bullet: the plant. One btMultiBody with its base at the root link (fixed,
// or free with PhysicsOptions::fixed_base = false), built from a model::RobotModel, stepped at a fixed time step with the motor torques
// last set. Controllers are separate (position_servo.h, as Drake keeps a plant and its
// controllers apart): they read the plant's state, mass matrix and gravity torques and
// set torques, so a position servo, a torque mode or a hardware-like controller all
// drive the same plant.
//
// Building: links joined by fixed joints are merged into one rigid body (masses and
// inertias combined, collision shapes kept), so the solver only sees movable joints;
// link_poses() still reports every link. Collision geometry: URDF <collision> boxes,
// cylinders, spheres, and meshes as convex hulls. The base (root, and everything fixed
// to it: table, pedestal, posts) collides with every body but its direct children; the
// bodies collide with each other except with their parent and grandparent (by default:
// PhysicsOptions::self_collision, self_collision_skip_joints); shapes that overlap at the
// initial pose never collide (check_initial_pose). Gravity along world -z. Joint <dynamics> damping is applied as
// a passive torque; <dynamics> friction and <mimic> are ignored. Motor torques are
// clamped to the URDF effort limits, as an actuator saturates.
//
// Beside the robot: the floor (PhysicsOptions::floor, a plane at z = 0) and the scene's
// rigid bodies (add_body), which the robot's links touch; the fixed base does not touch
// static things (the floor, a static box), as neither can move.
//
// Deterministic: the same model, options and call sequence give bit-identical states.
#pragma once

#include "model/robot_model.h"
#include "sim/physics_options.h"
#include "sim/scene_body.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <stdexcept>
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

// Thrown by PhysicsWorld::step when the watchdog trips (PhysicsOptions::watchdog).
class PhysicsDiverged : public std::runtime_error {
 public:
  PhysicsDiverged(std::string joint, const std::string& what) : std::runtime_error(what), joint_(std::move(joint)) {}
  const std::string& joint() const { return joint_; }  // the URDF joint at fault

 private:
  std::string joint_;
};

class PhysicsWorld {
 public:
  // Shares ownership of `model`. Throws std::invalid_argument for a null model or invalid
  // options, std::runtime_error for a model Bullet cannot take (names the link). Starts
  // at rest at q = 0 clamped into the limits, with zero motor torques.
  PhysicsWorld(std::shared_ptr<const model::RobotModel> model, const PhysicsOptions& options = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const model::RobotModel& model() const;
  const std::shared_ptr<const model::RobotModel>& shared_model() const;
  // Whether Bullet computes in double precision (the EYEHAND_BULLET_DOUBLE build).
  static bool double_precision();
  const PhysicsOptions& options() const;
  int dof() const;  // number of movable joints

  // Per movable joint, from the URDF: position limits (rad or m, +-inf for continuous
  // joints), effort limits (N m or N) and velocity limits (rad/s or m/s; +inf where the
  // URDF states none), passive <dynamics> damping (N m s/rad or N s/m).
  const Eigen::VectorXd& lower_limits() const;
  const Eigen::VectorXd& upper_limits() const;
  const Eigen::VectorXd& effort_limits() const;
  const Eigen::VectorXd& velocity_limits() const;
  const Eigen::VectorXd& joint_damping() const;

  // Motor torques (N m) or forces (N) applied at every following step until set again,
  // clamped to the effort limits. Throws std::invalid_argument on a wrong size or a
  // non-finite value.
  void set_joint_torques(const Eigen::VectorXd& torques);
  const Eigen::VectorXd& joint_torques() const;  // as applied, after clamping
  // Teleports the joints (clamped into the limits) with zero velocity. A controller
  // holding targets must be told (PositionServo::hold). Same throws as set_joint_torques.
  void set_joint_positions(const Eigen::VectorXd& q);

  // One physics step of options().time_step. Throws PhysicsDiverged when the watchdog
  // trips (the state stays as the step left it, for inspection).
  void step();
  long long steps() const;  // steps taken since construction
  double time() const;      // simulated seconds since construction

  JointState joint_state() const;
  // world_T_link for every link, model order, from Bullet's state.
  std::vector<Eigen::Isometry3d> link_poses() const;
  Eigen::Isometry3d link_pose(int link) const;
  // Joint-space mass matrix at the current state (kg m^2, kg), dof x dof.
  Eigen::MatrixXd mass_matrix() const;
  // Gravity torque of the model's masses at the current state (what compensation adds).
  Eigen::VectorXd gravity_torques() const;

  // Contacts found in the last step (not updated by set_joint_positions until the next
  // step), each pair once with its deepest point.
  std::vector<ContactPair> contacts() const;
  double max_penetration() const;  // m, 0 when nothing overlaps
  // Whether contacts between two links (model indices) are computed at all: false for
  // links of one rigid body and for pairs the collision filter drops. Throws
  // std::invalid_argument for an index out of range.
  bool collides(int link_a, int link_b) const;

  // A rigid body beside the robot (scene_body.h), at its pose; add bodies before the
  // first step, so that check_initial_pose sees them. Returns its index. Throws
  // std::invalid_argument for an invalid body (SceneBody::validate).
  int add_body(const SceneBody& body);
  int body_count() const;
  const std::string& body_name(int body) const;  // throws std::out_of_range
  Eigen::Isometry3d body_pose(int body) const;    // world_T_body now
  // Teleports a body (static ones too: the target placer moves its ball so), at rest.
  // Throws std::invalid_argument for a pose that is not finite, std::out_of_range.
  void set_body_pose(int body, const Eigen::Isometry3d& world_T_body);

  // The lowest world z of the robot's collision shapes at the current pose (m), margins
  // included, as the floor's contacts see them; +infinity for a robot without shapes.
  double lowest_point() const;

  // Checks the current pose as the initial one, reporting what would make it misbehave
  // (warnings): shapes that overlap would push their joints apart from the first step on
  // (public URDFs often have collision meshes coarser than the clearance between their
  // links), so every such pair of colliders is excluded for the rest of the run
  // (excluded_overlaps); a link that starts inside the floor or a scene body is named
  // with it and the depth, and that pair is excluded the same way; a joint whose effort
  // limit is below the gravity torque it carries here cannot hold the pose and is named
  // with both torques. The first step() calls it when nothing has; call it after placing
  // the robot at its initial pose.
  void check_initial_pose();
  const std::vector<ContactPair>& excluded_overlaps() const;  // by link, with the depth (m)
  // What the plant took differently from what the URDF may have meant, one sentence each
  // naming the joint or links: efforts or velocities of 0 (no limit), overlaps excluded,
  // efforts below the gravity torque at the initial pose.
  const std::vector<std::string>& warnings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eyehand::sim
