// Every call into one backend on a thread of its own, each bounded by a deadline. A
// plugin is code the rig cannot see into (a driver waiting on a device that went silent, a
// lock never released): past a deadline the caller gets kDeviceError naming the backend,
// the call and the deadline instead of hanging, and from then on nothing of that backend
// is entered again, by any call, until the rig lets go of it. The thread is made once,
// not per call, so a backend with thread-bound state (an OpenGL context, a device handle)
// is created, called and destroyed on the same thread.
//
// A call must not touch the caller's stack: a late call goes on running after its caller
// returned. Calls take their arguments by value and leave results in buffers they share
// with the caller (get() does that).
#pragma once

#include "rig/status.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace eyehand::rig {

// What bounds a call, and its key in the backend's `backends:` section.
enum class CallKind {
  kConfigure,  // create, make_*, configure, destruction: `configure_deadline`
  kStep,       // step, activate, deactivate, cleanup, on_rig_*, info_json: `step_deadline`
  kIo,         // component reads and writes, clock, ground truth, target: `read_deadline`
};

struct CallDeadlines {
  double configure_s = 30.0;
  double step_s = 1.0;
  double io_s = 0.25;
  double of(CallKind kind) const;
  // Throws std::invalid_argument naming the deadline unless each is > 0 and finite.
  void validate(const std::string& backend) const;
};

class BackendThread {
 public:
  // Starts the thread. Throws std::invalid_argument from deadlines.validate().
  BackendThread(std::string backend, CallDeadlines deadlines);
  // Ends the thread and destroys what hold() was given, there. When a late call is still
  // running (the backend hung), the thread is left to it and everything held is kept
  // alive for good: destroying an object one of its own calls is inside cannot be made safe.
  ~BackendThread();
  BackendThread(const BackendThread&) = delete;
  BackendThread& operator=(const BackendThread&) = delete;

  // Runs `call` on the thread and waits at most the deadline of `kind`. Returns its status;
  // kDeviceError "backend 'B': ENTRY() threw: ..." when it threw; kDeviceError "backend
  // 'B': ENTRY() did not return within its KEY of D s; ..." when late, and that error at
  // once, without running `call`, ever after.
  Status run(CallKind kind, const char* entry, std::function<Status()> call);
  // The same for calls that report by exception: rethrows what `call` threw as a copy the
  // program owns (ConfigError, std::invalid_argument, std::logic_error, else
  // std::runtime_error with its what()), and throws std::runtime_error with the message
  // above when late or after a miss.
  void run_or_throw(CallKind kind, const char* entry, std::function<void()> call);
  // run_or_throw for a call with a result.
  template <typename T>
  T get(CallKind kind, const char* entry, std::function<T()> call) {
    auto out = std::make_shared<std::optional<T>>();
    run_or_throw(kind, entry, [out, call = std::move(call)] { out->emplace(call()); });
    return std::move(**out);
  }

  // Destroys `object` on the thread (at the configure deadline); when the backend hung,
  // or the destruction does not return in time, it is kept alive for good instead.
  void dispose(std::shared_ptr<void> object);

  bool hung() const { return !hung_.empty(); }
  // "backend 'B': ENTRY() did not return ...", "" until a call missed its deadline.
  const std::string& hung_message() const { return hung_; }
  // Hung, and the late call has still not come back: the backend is inside it.
  bool call_running() const;
  const std::string& backend() const { return backend_; }
  const CallDeadlines& deadlines() const { return deadlines_; }

 private:
  struct Shared;
  struct Job;
  // Runs the job; false when it missed its deadline (hung_ is then set).
  bool wait_for(const std::shared_ptr<Job>& job, CallKind kind, const char* entry);

  std::shared_ptr<Shared> shared_;
  std::string backend_;
  CallDeadlines deadlines_;
  std::string hung_;
};

// Keeps `object` alive until the process ends, never destroyed: the parts of a backend
// whose call never returned. Held from a global, so leak checkers see it as reachable.
void keep_forever(std::shared_ptr<void> object);

}  // namespace eyehand::rig
