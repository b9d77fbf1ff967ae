// The rig's stop from outside its control loop (a signal's watcher thread): the devices
// stop at once (Backend::halt_now, which each backend serialises with its own I/O), and
// the loop's own thread carries out the rest in step() (refusing commands, holding the
// groups, the status that ends the run). release_now() lets go the same way.
#include "rig/rig.h"

#include "rig/rig_slots.h"

namespace eyehand::rig {

bool Rig::request_stop(const std::string& reason) {
  if (state_ != LifecycleState::kActive) return false;
  {
    std::lock_guard lock(stop_mutex_);
    requested_reason_ = reason.empty() ? std::string("stop requested") : reason;
  }
  stop_requested_ = true;
  // The devices stop now, not at the loop's next step: a loop that is slow this tick (a
  // long observation, a loaded machine) must not delay a stop.
  std::lock_guard lock(devices_mutex_);
  for (std::size_t i = 0; i < backends_.size(); ++i) {
    if (!hung(i) && backends_[i]->backend) backends_[i]->backend->halt_now();
  }
  return true;
}

bool Rig::serve_stop_request() {
  if (!stop_requested_.exchange(false) || emergency_stopped()) return false;
  std::string reason;
  {
    std::lock_guard lock(stop_mutex_);
    reason = requested_reason_;
  }
  (void)emergency_stop(reason);  // a group that cannot be read still holds its last set point
  return true;
}

void Rig::release_now() noexcept {
  std::lock_guard lock(devices_mutex_);
  for (std::size_t i = 0; i < backends_.size(); ++i) {
    if (!hung(i) && backends_[i]->backend) backends_[i]->backend->release_now();
  }
}

}  // namespace eyehand::rig
