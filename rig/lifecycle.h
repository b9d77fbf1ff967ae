// The lifecycle every rig component (and the rig itself) goes through, as in
// ros2_control: unconfigured -> configure -> inactive -> activate -> active, and back
// with deactivate and cleanup. Cleanup returns to unconfigured, from where configure
// works again: no state is a dead end.
#pragma once

#include <string>

namespace eyehand::rig {

enum class LifecycleState { kUnconfigured, kInactive, kActive };

const char* lifecycle_state_name(LifecycleState state);

// Base of every component. Public methods check the transition and call the
// protected do_*() hooks. Throws std::logic_error for a transition that is not
// allowed from the current state (a bug in the caller); configure and activate
// errors from the device are std::runtime_error with a message naming the component.
class Component {
 public:
  explicit Component(std::string name) : name_(std::move(name)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  LifecycleState lifecycle_state() const { return state_; }
  bool is_active() const { return state_ == LifecycleState::kActive; }

  // unconfigured -> inactive: opens the device, reads its spec. Throws on failure
  // and stays unconfigured.
  void configure();
  // inactive -> active: sets each command to the measured state so nothing jumps.
  void activate();
  // active -> inactive: stops commanding (holds the last position on hardware).
  void deactivate();
  // inactive -> unconfigured: releases the device. From active, deactivates first.
  void cleanup();

  // Set by the rig when the component's backend stopped answering (a step past its
  // deadline, rig/backend_thread.h): every later read or write returns kDeviceError
  // with `reason` without reaching the backend, and deactivate / cleanup change the
  // state without calling the do_*() hooks.
  void mark_unreachable(std::string reason) { unreachable_ = std::move(reason); }
  const std::string& unreachable() const { return unreachable_; }

 protected:
  virtual void do_configure() {}
  virtual void do_activate() {}
  virtual void do_deactivate() {}
  virtual void do_cleanup() {}

 private:
  void require(LifecycleState expected, const char* transition) const;

  std::string name_;
  LifecycleState state_ = LifecycleState::kUnconfigured;
  std::string unreachable_;
};

}  // namespace eyehand::rig
