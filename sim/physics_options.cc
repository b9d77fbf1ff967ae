#include "sim/physics_options.h"
#include "model/core/field_check.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace eyehand::sim {
void PhysicsOptions::validate() const {
  const FieldCheck require("PhysicsOptions");
  require(std::isfinite(time_step) && time_step > 0 && time_step <= 0.05, "time_step", time_step,
          "must be in (0, 0.05] s");
  require(substeps_per_tick >= 1, "substeps_per_tick", substeps_per_tick, "must be at least 1");
  require(std::isfinite(gravity), "gravity", gravity, "must be finite");
  require(self_collision_skip_joints >= 1, "self_collision_skip_joints", self_collision_skip_joints,
          "must be at least 1 (a body never collides with its parent)");
  require(solver_iterations >= 1, "solver_iterations", solver_iterations, "must be at least 1");
  require(std::isfinite(collision_margin) && collision_margin >= 0 && collision_margin < 0.05, "collision_margin",
          collision_margin, "must be in [0, 0.05) m");
  require(std::isfinite(min_body_mass) && min_body_mass > 0, "min_body_mass", min_body_mass, "must be positive");
  require(std::isfinite(min_body_inertia) && min_body_inertia > 0, "min_body_inertia", min_body_inertia,
          "must be positive");
  require(std::isfinite(watchdog_limit_margin) && watchdog_limit_margin > 0, "watchdog_limit_margin",
          watchdog_limit_margin, "must be positive");
  require(std::isfinite(watchdog_velocity_factor) && (watchdog_velocity_factor == 0 || watchdog_velocity_factor >= 1),
          "watchdog_velocity_factor", watchdog_velocity_factor, "must be 0 (off) or at least 1");
  require(std::isfinite(floor_friction) && floor_friction >= 0 && floor_friction <= 10, "floor_friction", floor_friction,
          "must be in [0, 10]");
  require(std::isfinite(floor_restitution) && floor_restitution >= 0 && floor_restitution <= 1, "floor_restitution",
          floor_restitution, "must be in [0, 1]");
  require(std::isfinite(watchdog_velocity_cap) && watchdog_velocity_cap > 0, "watchdog_velocity_cap",
          watchdog_velocity_cap, "must be positive");
}

}  // namespace eyehand::sim
