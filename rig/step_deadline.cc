#include "rig/step_deadline.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace eyehand::rig {

// What the caller and the stepping thread share; the thread holds it too, so it
// outlives a stepper whose thread was left running.
struct DeadlineStepper::Shared {
  std::shared_ptr<Backend> backend;
  std::mutex mutex;
  std::condition_variable wake;  // to the thread: a step is wanted, or quit
  std::condition_variable done;  // to the caller: the step returned
  bool wanted = false;
  bool finished = false;
  bool quit = false;
  Status result;
  std::thread thread;
};

DeadlineStepper::DeadlineStepper(std::shared_ptr<Backend> backend, std::string name, double deadline_s)
    : shared_(std::make_shared<Shared>()), name_(std::move(name)), deadline_s_(deadline_s) {
  if (!backend) throw std::invalid_argument("DeadlineStepper: no backend");
  if (!(deadline_s > 0) || !std::isfinite(deadline_s))
    throw std::invalid_argument("backend '" + name_ + "': step_deadline = " + std::to_string(deadline_s) + " must be > 0 s");
  shared_->backend = std::move(backend);
  std::shared_ptr<Shared> s = shared_;
  shared_->thread = std::thread([s] {
    std::unique_lock lock(s->mutex);
    for (;;) {
      s->wake.wait(lock, [&] { return s->wanted || s->quit; });
      if (s->quit) return;
      s->wanted = false;
      lock.unlock();
      Status r;
      try {
        r = s->backend->step();
      } catch (const std::exception& e) {
        r = Status(StatusCode::kDeviceError, std::string("step() threw: ") + e.what());
      } catch (...) {
        r = Status(StatusCode::kDeviceError, "step() threw a non-standard exception");
      }
      lock.lock();
      s->result = std::move(r);
      s->finished = true;
      s->done.notify_all();
    }
  });
}

DeadlineStepper::~DeadlineStepper() {
  const bool running = step_running();  // a late step that came back left the thread idle
  {
    std::lock_guard lock(shared_->mutex);
    shared_->quit = true;
  }
  shared_->wake.notify_all();
  if (!running) {
    shared_->thread.join();
    return;
  }
  // The thread is inside the backend's step: it cannot be joined, and the backend it
  // is in cannot be destroyed. Both are left.
  std::fprintf(stderr, "eyehand: backend '%s' has not returned from step(); it is left running, not destroyed\n",
               name_.c_str());
  keep_forever(shared_->backend);
  shared_->thread.detach();
}

bool DeadlineStepper::step_running() const {
  std::lock_guard lock(shared_->mutex);
  return hung() && !shared_->finished;
}

void keep_forever(std::shared_ptr<void> object) {
  static std::mutex mutex;
  static auto* kept = new std::vector<std::shared_ptr<void>>();  // never destroyed
  std::lock_guard lock(mutex);
  kept->push_back(std::move(object));
}

Status DeadlineStepper::step() {
  if (hung()) return {StatusCode::kDeviceError, hung_};
  std::unique_lock lock(shared_->mutex);
  shared_->finished = false;
  shared_->wanted = true;
  shared_->wake.notify_all();
  const auto limit = std::chrono::duration<double>(deadline_s_);
  if (!shared_->done.wait_for(lock, limit, [&] { return shared_->finished; })) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", deadline_s_);
    hung_ = "backend '" + name_ + "': step() did not return within its step_deadline of " + buf +
            " s; the rig no longer calls it (clean up and configure the rig again)";
    return {StatusCode::kDeviceError, hung_};
  }
  return shared_->result;
}

}  // namespace eyehand::rig
