// A deadline on a backend's step(): the step runs on a thread of its own and the rig
// waits for it at most `deadline_s`. A plugin's step() is code the rig cannot see into
// (a driver waiting on a device that went silent, a lock never released); past the
// deadline the rig gets kDeviceError naming the backend instead of hanging, and stops
// calling that backend (Rig::step). The thread is made once, not per tick, so a backend
// with thread-bound state (an OpenGL context, a device handle) sees every step on the
// same thread.
#pragma once

#include "rig/backend.h"
#include "rig/status.h"

#include <memory>
#include <string>

namespace eyehand::rig {

class DeadlineStepper {
 public:
  // Throws std::invalid_argument unless deadline_s > 0 and finite, or backend is null.
  DeadlineStepper(std::shared_ptr<Backend> backend, std::string name, double deadline_s);
  // Ends the thread. When a step is still running there (the backend hung), the thread
  // is left to it, and it keeps the backend alive for good: destroying an object that
  // one of its own calls is still inside cannot be made safe.
  ~DeadlineStepper();
  DeadlineStepper(const DeadlineStepper&) = delete;
  DeadlineStepper& operator=(const DeadlineStepper&) = delete;

  // The backend's step(), or kDeviceError "backend 'NAME': step() did not return within
  // D s" when it does not in time. After that every call returns that error at once
  // (the backend's step is never entered again), even once the late step has returned.
  Status step();
  bool hung() const { return !hung_.empty(); }
  // Hung and the late step has still not come back: the backend is inside it.
  bool step_running() const;
  double deadline_s() const { return deadline_s_; }

 private:
  struct Shared;
  std::shared_ptr<Shared> shared_;
  std::string name_;
  double deadline_s_;
  std::string hung_;  // the error, once a step missed its deadline
};

// Keeps `object` alive until the process ends, never destroyed: the parts of a backend
// whose step never returned. Held from a global, so leak checkers see it as reachable.
void keep_forever(std::shared_ptr<void> object);

}  // namespace eyehand::rig
