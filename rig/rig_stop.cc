// The rig's stop from outside its control loop (a signal's watcher thread): asked for
// here, carried out by the loop's own thread in step(), so that no device is talked to
// from two threads; only release_now() reaches into the backends from another thread,
// and each backend serialises that with its own I/O.
#include "rig/rig.h"

namespace eyehand::rig {

bool Rig::request_stop(const std::string& reason) {
  if (state_ != LifecycleState::kActive) return false;
  {
    std::lock_guard lock(stop_mutex_);
    requested_reason_ = reason.empty() ? std::string("stop requested") : reason;
  }
  stop_requested_ = true;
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
    if (!hung(i)) backends_[i].second->release_now();
  }
}

}  // namespace eyehand::rig
