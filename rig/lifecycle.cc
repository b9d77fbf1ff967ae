#include "rig/lifecycle.h"

#include <stdexcept>

namespace eyehand::rig {

const char* lifecycle_state_name(LifecycleState state) {
  switch (state) {
    case LifecycleState::kUnconfigured: return "unconfigured";
    case LifecycleState::kInactive: return "inactive";
    case LifecycleState::kActive: return "active";
  }
  return "unknown";
}

void Component::require(LifecycleState expected, const char* transition) const {
  if (state_ != expected) {
    throw std::logic_error("component '" + name_ + "': " + transition + " needs state " +
                           lifecycle_state_name(expected) + ", but it is " + lifecycle_state_name(state_));
  }
}

void Component::configure() {
  require(LifecycleState::kUnconfigured, "configure");
  if (!unreachable_.empty()) throw std::runtime_error(unreachable_);
  do_configure();
  state_ = LifecycleState::kInactive;
}

void Component::activate() {
  require(LifecycleState::kInactive, "activate");
  if (!unreachable_.empty()) throw std::runtime_error(unreachable_);
  do_activate();
  state_ = LifecycleState::kActive;
}

void Component::deactivate() {
  require(LifecycleState::kActive, "deactivate");
  if (unreachable_.empty()) do_deactivate();
  state_ = LifecycleState::kInactive;
}

void Component::cleanup() {
  if (state_ == LifecycleState::kActive) deactivate();
  if (state_ == LifecycleState::kUnconfigured) return;
  if (unreachable_.empty()) do_cleanup();
  state_ = LifecycleState::kUnconfigured;
}

}  // namespace eyehand::rig
