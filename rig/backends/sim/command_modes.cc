#include "rig/backends/sim/command_modes.h"

#include <algorithm>
#include <cmath>

namespace eyehand::rig::simb {

void SimShared::CommandModes::resize(std::size_t joints) {
  mode.assign(joints, ControlMode::kPosition);
  value = Eigen::VectorXd::Zero(static_cast<int>(joints));
}

bool SimShared::CommandModes::any(ControlMode m) const { return std::find(mode.begin(), mode.end(), m) != mode.end(); }

void step_with_command_modes(SimShared& s) {
  const SimShared::CommandModes& c = s.command_modes;
  const double tick = static_cast<double>(s.tick_ns) * 1e-9;
  for (std::size_t i = 0; i < c.mode.size(); ++i) {
    if (c.mode[i] != ControlMode::kVelocity) continue;
    const model::Joint& j = s.model().joints[s.movable[i]];
    const int q = static_cast<int>(i);
    const double lo = std::isfinite(j.lower) ? j.lower : -INFINITY, hi = std::isfinite(j.upper) ? j.upper : INFINITY;
    s.targets[q] = std::clamp(s.targets[q] + c.value[q] * tick, lo, hi);
  }
  s.servo->set_targets(s.targets);
  if (!c.any(ControlMode::kEffort)) return sim::step_tick(*s.world, *s.servo);
  for (int k = 0; k < s.world->options().substeps_per_tick; ++k) {
    Eigen::VectorXd tau = s.servo->torques(*s.world);
    for (std::size_t i = 0; i < c.mode.size(); ++i)
      if (c.mode[i] == ControlMode::kEffort) tau[static_cast<int>(i)] = c.value[static_cast<int>(i)];
    s.world->set_joint_torques(tau);
    s.world->step();
  }
}

}  // namespace eyehand::rig::simb
