// How the sim backend's physics runs: its `physics:` section, read in one place for the
// backend and for the commands that drive the same physics without it (`eyehand sim`).
#pragma once

#include "rig/backend.h"
#include "rig/params.h"
#include "sim/physics_options.h"
#include "sim/position_servo.h"

namespace eyehand::rig::simb {

// Upper bounds of the physics keys: 10,000 substeps is 24 us steps at the default tick,
// far finer than any robot needs, and still seconds per tick at worst.
inline constexpr int kMaxSubsteps = 10'000;
inline constexpr int kMaxSolverIterations = 1'000;

struct PhysicsSettings {
  sim::PhysicsOptions physics;
  sim::PositionServoOptions servo;
};

// From the sim backend's section (`backend`: physics: {substeps, time_step, gravity,
// control_frequency_hz, control_damping_ratio, gravity_compensation, limit_velocity,
// solver_iterations, self_collision}); time_step x substeps must make `tick_seconds`.
// Throws ConfigError naming the key and the value.
PhysicsSettings read_physics_settings(const Params& backend, double tick_seconds);
// The same from a sim backend's context, with the world the rig file describes: the
// floor (scene.floor: collide, friction, restitution) and whether the base is free.
PhysicsSettings read_physics_settings(const BackendContext& context);

}  // namespace eyehand::rig::simb
