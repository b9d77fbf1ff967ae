#include "rig/backends/sim/physics_settings.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace eyehand::rig::simb {

PhysicsSettings read_physics_settings(const Params& backend, double tick_seconds) {
  PhysicsSettings out;
  sim::PhysicsOptions& physics = out.physics;
  const Params ph = backend.section("physics");
  const bool has_step = ph.has("time_step"), has_substeps = ph.has("substeps");
  // Bounded above as well: a billion substeps is hours per tick with no sign of progress.
  physics.substeps_per_tick = ph.get_in<int>("substeps", physics.substeps_per_tick, 1, kMaxSubsteps);
  physics.time_step = ph.get_in<double>("time_step", tick_seconds / physics.substeps_per_tick,
                                        tick_seconds / kMaxSubsteps, tick_seconds, "s");
  if (has_step && !has_substeps) {
    physics.substeps_per_tick = static_cast<int>(std::lround(tick_seconds / physics.time_step));
  }
  if (std::abs(physics.time_step * physics.substeps_per_tick - tick_seconds) > 1e-9) {
    ph.fail(has_step ? "time_step" : "substeps",
            "time_step * substeps = " + std::to_string(physics.time_step * physics.substeps_per_tick) +
                " s must equal the rig tick " + std::to_string(tick_seconds) + " s");
  }
  physics.gravity = ph.get<double>("gravity", physics.gravity);
  sim::PositionServoOptions& servo = out.servo;
  servo.control_frequency_hz = ph.get<double>("control_frequency_hz", servo.control_frequency_hz);
  servo.control_damping_ratio = ph.get<double>("control_damping_ratio", servo.control_damping_ratio);
  servo.gravity_compensation = ph.get<bool>("gravity_compensation", servo.gravity_compensation);
  servo.limit_velocity = ph.get<bool>("limit_velocity", servo.limit_velocity);
  physics.solver_iterations = ph.get_in<int>("solver_iterations", physics.solver_iterations, 1, kMaxSolverIterations);
  if (ph.has("self_collision")) {
    // true / false: what the key meant before it had modes.
    const std::string mode = ph.require<std::string>("self_collision");
    if (mode == "none") physics.self_collision = sim::SelfCollision::kNone;
    else if (mode == "base" || mode == "false") physics.self_collision = sim::SelfCollision::kBase;
    else if (mode == "adjacent_excluded" || mode == "true") physics.self_collision = sim::SelfCollision::kAdjacentExcluded;
    else if (mode == "all") physics.self_collision = sim::SelfCollision::kAll;
    else ph.fail("self_collision", "unknown mode '" + mode + "' (none, base, adjacent_excluded, all)");
  }
  ph.finish();
  try {
    physics.validate();
    servo.validate(physics.time_step);
  } catch (const std::invalid_argument& e) {
    ph.fail("", e.what());
  }
  return out;
}

PhysicsSettings read_physics_settings(const BackendContext& context) {
  PhysicsSettings out = read_physics_settings(context.params, context.tick_seconds);
  out.physics.floor = context.scene.floor.collide;
  out.physics.floor_friction = context.scene.floor.friction;
  out.physics.floor_restitution = context.scene.floor.restitution;
  out.physics.fixed_base = context.model_base_mode != BaseMode::kFree;
  return out;
}

}  // namespace eyehand::rig::simb
