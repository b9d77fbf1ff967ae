#include "rig/joint_group.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace eyehand::rig {

const char* control_mode_name(ControlMode mode) {
  switch (mode) {
    case ControlMode::kPosition: return "position";
    case ControlMode::kVelocity: return "velocity";
    case ControlMode::kEffort: return "effort";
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
  if (!unreachable().empty()) return {StatusCode::kDeviceError, unreachable()};
  if (lifecycle_state() == LifecycleState::kUnconfigured) {
    return {StatusCode::kNotActive, "joint group '" + name() + "' is not configured"};
  }
  state.position.resize(spec_.size());
  state.velocity.resize(spec_.size());
  state.effort.resize(spec_.size());
  const Status s = do_read(state);
  if (!s && s.code() != StatusCode::kStale) return s;
  if (Status bad = check_output(state); !bad) return bad;
  state.period_s = 0.0;
  if (!history_.empty() && same_clock(state.stamp, history_.back().stamp) && state.stamp.sequence != history_.back().stamp.sequence)
    state.period_s = static_cast<double>(state.stamp.time_ns - history_.back().stamp.time_ns) * 1e-9;
  if (history_.empty() || state.stamp.sequence != history_.back().stamp.sequence ||
      !same_clock(state.stamp, history_.back().stamp)) {
    if (!history_.empty() && (!same_clock(state.stamp, history_.back().stamp) || state.stamp.time_ns < history_.back().stamp.time_ns)) {
      history_.clear();  // another clock, or time went back (a reconfigured device): start again
    }
    history_.push_back(state);
    if (history_.size() > kHistoryLength) history_.pop_front();
  }
  return s;
}

Status JointGroup::check_output(const JointGroupState& state) const {
  if (const std::string bad = check_stamp(state.stamp, "joint group '" + name() + "'"); !bad.empty()) {
    return {StatusCode::kDeviceError, bad};
  }
  const std::size_t n = spec_.size();
  for (const auto& [v, what] : {std::pair{&state.position, "positions"}, std::pair{&state.velocity, "velocities"},
                                std::pair{&state.effort, "efforts"}}) {
    if (v->size() != n) {
      return {StatusCode::kDeviceError, "joint group '" + name() + "': the backend returned " + std::to_string(v->size()) + " " + what +
                                            " for " + std::to_string(n) + " joints"};
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite((*v)[i])) {
        std::ostringstream msg;
        msg << "joint group '" << name() << "': the backend returned " << (*v)[i] << " in " << what << " of joint '"
            << spec_.joints[i].name << "'";
        return {StatusCode::kDeviceError, msg.str()};
      }
    }
  }
  return Status::ok();
}

Status JointGroup::read_at(const SampleStamp& when, JointGroupState& state) {
  const Status s = read(state);
  if (!s || history_.size() < 2 || !same_clock(state.stamp, when) || when.time_ns >= state.stamp.time_ns) return s;
  for (std::size_t k = history_.size() - 1; k > 0; --k) {
    const JointGroupState& a = history_[k - 1];
    const JointGroupState& b = history_[k];
    if (when.time_ns < a.stamp.time_ns) continue;
    if (when.time_ns == a.stamp.time_ns) {
      state = a;
      return s;
    }
    const double f = static_cast<double>(when.time_ns - a.stamp.time_ns) / static_cast<double>(b.stamp.time_ns - a.stamp.time_ns);
    for (std::size_t i = 0; i < state.position.size(); ++i) {
      state.position[i] = a.position[i] + f * (b.position[i] - a.position[i]);
      state.velocity[i] = a.velocity[i] + f * (b.velocity[i] - a.velocity[i]);
      state.effort[i] = a.effort[i] + f * (b.effort[i] - a.effort[i]);
    }
    state.stamp = {when.time_ns, when.domain, b.stamp.sequence, b.stamp.device};
    return s;
  }
  state = history_.front();  // older than anything recorded: the caller sees the gap
  return s;
}

Status JointGroup::write(const JointCommand& command) {
  if (!unreachable().empty()) return {StatusCode::kDeviceError, unreachable()};
  if (!is_active()) {
    return {StatusCode::kNotActive, "joint group '" + name() + "' is " +
                                        lifecycle_state_name(lifecycle_state()) + ", not active"};
  }
  if (emergency_stopped()) {
    return {StatusCode::kEmergencyStop, "joint group '" + name() + "' is in emergency stop (" + stop_reason_ +
                                            "): it holds its position; deactivate and activate to command it again"};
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
  if (command.mode != ControlMode::kPosition) return write_rate_or_effort(command);
  if (mode_ != ControlMode::kPosition) {
    // Back from velocity or effort: the steps start where the joints are, not where the
    // last position set point was.
    JointGroupState state;
    if (Status r = read(state); !r) return r;
    tick_start_ = last_command_ = state.position;
  }
  // Limited against the set point of the tick before, so several writes within one
  // tick still move it one step at most.
  std::vector<double> setpoint = step_toward(tick_start_, targets);
  Status s = do_write(setpoint);
  if (s) {
    last_command_ = std::move(setpoint);
    goal_ = std::move(targets);
    written_this_tick_ = true;
    mode_ = ControlMode::kPosition;
  }
  return s;
}

Status JointGroup::write_rate_or_effort(const JointCommand& command) {
  std::vector<double> values = command.values;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const JointSpec& j = spec_.joints[i];
    double limit = command.mode == ControlMode::kVelocity ? (max_velocity_.empty() ? j.max_velocity : max_velocity_[i]) : j.max_effort;
    if (limit > 0) values[i] = std::clamp(values[i], -limit, limit);
  }
  const Status s = command.mode == ControlMode::kVelocity ? do_write_velocity(values) : do_write_effort(values);
  if (s) mode_ = command.mode;
  return s;
}

std::vector<double> JointGroup::step_toward(const std::vector<double>& from, const std::vector<double>& goal) const {
  std::vector<double> out = goal;
  if (max_velocity_.empty() || from.size() != out.size()) return out;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double step = max_velocity_[i] * tick_seconds_;
    out[i] = from[i] + std::clamp(goal[i] - from[i], -step, step);
  }
  return out;
}

void JointGroup::limit_steps(std::vector<double> max_velocity, double tick_seconds) {
  if (!(std::isfinite(tick_seconds) && tick_seconds > 0)) {
    throw std::invalid_argument("joint group '" + name() + "': step limit tick " + std::to_string(tick_seconds) + " s must be > 0");
  }
  if (max_velocity.size() != spec_.size()) {
    throw std::invalid_argument("joint group '" + name() + "': " + std::to_string(max_velocity.size()) +
                                " velocity limits for " + std::to_string(spec_.size()) + " joints");
  }
  for (std::size_t i = 0; i < max_velocity.size(); ++i) {
    if (!(std::isfinite(max_velocity[i]) && max_velocity[i] > 0)) {
      std::ostringstream msg;
      msg << "joint group '" << name() << "': velocity limit of joint '" << spec_.joints[i].name << "' is "
          << max_velocity[i] << ", expected a finite number > 0";
      throw std::invalid_argument(msg.str());
    }
  }
  max_velocity_ = std::move(max_velocity);
  tick_seconds_ = tick_seconds;
}

Status JointGroup::emergency_stop(const std::string& reason) {
  if (!unreachable().empty()) return {StatusCode::kDeviceError, unreachable()};
  if (!is_active()) {
    return {StatusCode::kNotActive, "joint group '" + name() + "' is " + lifecycle_state_name(lifecycle_state()) + ", not active"};
  }
  stop_reason_ = reason.empty() ? std::string("emergency stop") : reason;
  JointGroupState state;
  Status s = read(state);
  std::vector<double> hold = last_command_;
  if (s) {
    hold = state.position;
  } else if (!history_.empty()) {
    hold = history_.back().position;
  }
  for (std::size_t i = 0; i < hold.size() && i < spec_.size(); ++i) {
    hold[i] = std::clamp(hold[i], spec_.joints[i].lower, spec_.joints[i].upper);
  }
  // Sent whole: stopping where the joints are is no jump.
  const Status w = do_halt(hold);
  if (w) last_command_ = hold;
  goal_ = last_command_;
  tick_start_ = last_command_;
  written_this_tick_ = false;
  mode_ = ControlMode::kPosition;
  return s ? w : s;
}

Status JointGroup::advance_tick() {
  if (!unreachable().empty()) return {StatusCode::kDeviceError, unreachable()};
  if (!is_active() || emergency_stopped() || mode_ != ControlMode::kPosition) return Status::ok();
  Status s;
  if (!written_this_tick_ && last_command_ != goal_) {
    std::vector<double> setpoint = step_toward(last_command_, goal_);
    s = do_write(setpoint);
    if (s) last_command_ = std::move(setpoint);
  }
  tick_start_ = last_command_;
  written_this_tick_ = false;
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
  last_command_ = hold;
  goal_ = hold;
  tick_start_ = std::move(hold);
  written_this_tick_ = false;
  mode_ = ControlMode::kPosition;
  stop_reason_.clear();
}

}  // namespace eyehand::rig
