// Keeps a device backend's step() to the rig's tick on the host's steady clock. A
// simulator's tick is simulated time; a device's is wall time, and without a camera
// to wait for nothing else would slow the loop to the rate the protocols assume.
#pragma once

#include <algorithm>
#include <chrono>
#include <thread>

namespace eyehand::rig::device {

class TickPacer {
 public:
  explicit TickPacer(double tick_seconds)
      : tick_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(tick_seconds))) {}
  // Sleeps until one tick after the previous call's boundary; a late loop is not made
  // to catch up (the next boundary is one tick from now).
  void wait() {
    const auto now = std::chrono::steady_clock::now();
    if (next_ > now) std::this_thread::sleep_until(next_);
    next_ = std::max(next_, now) + tick_;
  }
  void reset() { next_ = {}; }

 private:
  std::chrono::steady_clock::duration tick_;
  std::chrono::steady_clock::time_point next_{};
};

}  // namespace eyehand::rig::device
