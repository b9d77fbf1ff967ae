#include "rig/backend_thread.h"

#include "rig/params.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace eyehand::rig {

namespace {

const char* deadline_key(CallKind kind) {
  switch (kind) {
    case CallKind::kConfigure: return "configure_deadline";
    case CallKind::kStep: return "step_deadline";
    case CallKind::kIo: return "read_deadline";
  }
  return "deadline";
}

// What a call threw, as an exception whose code and text the program owns: the plugin's
// own object (its vtable, its what()) lives in the plugin.
std::exception_ptr owned_copy() {
  try {
    throw;
  } catch (const ConfigError& e) {
    return std::make_exception_ptr(ConfigError(e));
  } catch (const std::invalid_argument& e) {
    return std::make_exception_ptr(std::invalid_argument(e.what()));
  } catch (const std::logic_error& e) {
    return std::make_exception_ptr(std::logic_error(e.what()));
  } catch (const std::exception& e) {
    return std::make_exception_ptr(std::runtime_error(e.what()));
  } catch (...) {
    return std::make_exception_ptr(std::runtime_error("a non-standard exception"));
  }
}

}  // namespace

double CallDeadlines::of(CallKind kind) const {
  switch (kind) {
    case CallKind::kConfigure: return configure_s;
    case CallKind::kStep: return step_s;
    case CallKind::kIo: return io_s;
  }
  return step_s;
}

void CallDeadlines::validate(const std::string& backend) const {
  for (CallKind kind : {CallKind::kConfigure, CallKind::kStep, CallKind::kIo}) {
    const double d = of(kind);
    if (!(d > 0) || !std::isfinite(d))
      throw std::invalid_argument("backend '" + backend + "': " + deadline_key(kind) + " = " + std::to_string(d) +
                                  " must be > 0 s");
  }
}

struct BackendThread::Job {
  std::function<void()> call;
  bool finished = false;
  std::exception_ptr error;
};

// What the caller and the thread share; the thread holds it too, so it outlives a
// BackendThread whose thread was left running.
struct BackendThread::Shared {
  std::mutex mutex;
  std::condition_variable wake;  // to the thread: a job is queued, or quit
  std::condition_variable done;  // to the caller: a job finished
  std::deque<std::shared_ptr<Job>> queue;
  std::shared_ptr<Job> running;  // the job inside the backend, null when idle
  bool quit = false;
  std::thread thread;
};

BackendThread::BackendThread(std::string backend, CallDeadlines deadlines)
    : shared_(std::make_shared<Shared>()), backend_(std::move(backend)), deadlines_(deadlines) {
  deadlines_.validate(backend_);
  std::shared_ptr<Shared> s = shared_;
  shared_->thread = std::thread([s] {
    std::unique_lock lock(s->mutex);
    for (;;) {
      s->wake.wait(lock, [&] { return !s->queue.empty() || s->quit; });
      if (s->queue.empty()) return;  // quit, nothing left
      std::shared_ptr<Job> job = std::move(s->queue.front());
      s->queue.pop_front();
      s->running = job;
      lock.unlock();
      try {
        job->call();
      } catch (...) {
        job->error = owned_copy();
      }
      job->call = nullptr;  // what it captured goes here, on this thread
      lock.lock();
      job->finished = true;
      s->running.reset();
      s->done.notify_all();
    }
  });
}

BackendThread::~BackendThread() {
  const bool running = call_running();
  {
    std::lock_guard lock(shared_->mutex);
    shared_->quit = true;
  }
  shared_->wake.notify_all();
  if (!running) {
    shared_->thread.join();
    return;
  }
  std::fprintf(stderr, "eyehand: %s; it is left running, not destroyed\n", hung_.c_str());
  shared_->thread.detach();
}

bool BackendThread::call_running() const {
  std::lock_guard lock(shared_->mutex);
  return hung() && shared_->running != nullptr;
}

bool BackendThread::wait_for(const std::shared_ptr<Job>& job, CallKind kind, const char* entry) {
  std::unique_lock lock(shared_->mutex);
  shared_->queue.push_back(job);
  shared_->wake.notify_all();
  const double deadline = deadlines_.of(kind);
  if (shared_->done.wait_for(lock, std::chrono::duration<double>(deadline), [&] { return job->finished; })) return true;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", deadline);
  hung_ = "backend '" + backend_ + "': " + entry + "() did not return within its " + deadline_key(kind) + " of " + buf +
          " s; the rig no longer calls it (clean up and configure the rig again)";
  return false;
}

Status BackendThread::run(CallKind kind, const char* entry, std::function<Status()> call) {
  if (hung()) return {StatusCode::kDeviceError, hung_};
  auto result = std::make_shared<Status>();
  auto job = std::make_shared<Job>();
  job->call = [result, call = std::move(call)] { *result = call(); };
  if (!wait_for(job, kind, entry)) return {StatusCode::kDeviceError, hung_};
  if (job->error) {
    try {
      std::rethrow_exception(job->error);
    } catch (const std::exception& e) {
      return {StatusCode::kDeviceError, "backend '" + backend_ + "': " + entry + "() threw: " + e.what()};
    }
  }
  return *result;
}

void BackendThread::run_or_throw(CallKind kind, const char* entry, std::function<void()> call) {
  if (hung()) throw std::runtime_error(hung_);
  auto job = std::make_shared<Job>();
  job->call = std::move(call);
  if (!wait_for(job, kind, entry)) throw std::runtime_error(hung_);
  if (job->error) std::rethrow_exception(job->error);
}

void BackendThread::dispose(std::shared_ptr<void> object) {
  if (!object) return;
  if (hung()) return keep_forever(std::move(object));
  // The job holds the last reference: the object dies on the thread, or lives on with a
  // destruction that did not come back.
  auto held = std::make_shared<std::shared_ptr<void>>(std::move(object));
  auto job = std::make_shared<Job>();
  job->call = [held] { held->reset(); };
  if (!wait_for(job, CallKind::kConfigure, "destructor")) keep_forever(held);
}

void keep_forever(std::shared_ptr<void> object) {
  static std::mutex mutex;
  static auto* kept = new std::vector<std::shared_ptr<void>>();  // never destroyed
  std::lock_guard lock(mutex);
  kept->push_back(std::move(object));
}

}  // namespace eyehand::rig
