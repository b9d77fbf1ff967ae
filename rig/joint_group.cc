#include "rig/joint_group.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace eyehand::rig {

const char* control_mode_name(ControlMode mode) {
  switch (mode) {
    case ControlMode::kPosition: return "position";
  }
  return "unknown";
}

std::vector<std::string> JointGroupSpec::names() const {
  std::vector<std::string> out;
  out.reserve(joints.size());
  for (const auto& j : joints) out.push_back(j.name);
  return out;
}

std::size_t JointGroupSpec::index(const std::string& joint) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint) return i;
  }
  std::string known;
  for (const auto& j : joints) known += (known.empty() ? "" : ", ") + j.name;
  throw std::out_of_range("no joint '" + joint + "' in this group (joints: " + known + ")");
}

Status JointGroup::read(JointGroupState& state) {
  if (lifecycle_state() == LifecycleState::kUnconfigured) {
    return {StatusCode::kNotActive, "joint group '" + name() + "' is not configured"};
  }
  state.position.resize(spec_.size());
  state.velocity.resize(spec_.size());
  state.effort.resize(spec_.size());
  return do_read(state);
}

Status JointGroup::write(const JointCommand& command) {
  if (!is_active()) {
    return {StatusCode::kNotActive, "joint group '" + name() + "' is " +
                                        lifecycle_state_name(lifecycle_state()) + ", not active"};
  }
  if (std::find(spec_.control_modes.begin(), spec_.control_modes.end(), command.mode) ==
      spec_.control_modes.end()) {
    return {StatusCode::kInvalidArgument, "joint group '" + name() + "' does not offer control mode " +
                                              control_mode_name(command.mode)};
  }
  if (command.values.size() != spec_.size()) {
    return {StatusCode::kInvalidArgument, "joint group '" + name() + "' takes " +
                                              std::to_string(spec_.size()) + " values, got " +
                                              std::to_string(command.values.size())};
  }
  std::vector<double> targets(command.values.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const double v = command.values[i];
    if (!std::isfinite(v)) {
      std::ostringstream msg;
      msg << "joint group '" << name() << "': command for joint '" << spec_.joints[i].name << "' is " << v
          << "; nothing applied";
      return {StatusCode::kInvalidArgument, msg.str()};
    }
    targets[i] = std::clamp(v, spec_.joints[i].lower, spec_.joints[i].upper);
  }
  Status s = do_write(targets);
  if (s) last_command_ = std::move(targets);
  return s;
}

void JointGroup::do_activate() {
  JointGroupState state;
  const Status s = read(state);
  if (!s) throw std::runtime_error("joint group '" + name() + "': cannot read the state to activate: " + s.to_string());
  std::vector<double> hold(state.position.size());
  for (std::size_t i = 0; i < hold.size(); ++i) {
    hold[i] = std::clamp(state.position[i], spec_.joints[i].lower, spec_.joints[i].upper);
  }
  const Status w = do_write(hold);
  if (!w) throw std::runtime_error("joint group '" + name() + "': cannot hold the measured position: " + w.to_string());
  last_command_ = std::move(hold);
}

}  // namespace eyehand::rig
