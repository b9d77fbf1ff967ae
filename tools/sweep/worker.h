// Sweep workers: processes that run points one after another inside themselves, so a
// short point pays no program start-up, EGL context or model loading of its own. A
// point's command line runs as it would in a process of its own (the same parsing, the
// same exit code, its output into the point's log); what a process keeps between points
// (the rendering context, loaded models) holds nothing a result depends on.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::sweep {

// Threads each of `jobs` workers may use on this machine: its hardware threads shared
// out, at least 1.
int threads_per_worker(int jobs);

// Where a worker finds its requests and writes its replies.
inline constexpr int kWorkerRequestFd = 3;
inline constexpr int kWorkerReplyFd = 4;

// What a worker does with one point's command line (argv[0] the program): the exit code.
using CommandRunner = std::function<int(const std::vector<std::string>& argv)>;

// The worker's side (`eyehand sweep worker`): reads one request a line on `request_fd`
// ({"argv": [...], "log": FILE}), runs it with standard output and error appended to FILE
// and standard input on /dev/null, and writes its exit code, a line, on `reply_fd`. Returns
// 0 when the requests end, 2 for a request it cannot read.
int serve_points(const CommandRunner& run, int request_fd, int reply_fd);

// The sweep's side: one worker process.
class Worker {
 public:
  // Starts `program` with `args` (argv after the program) as a worker, its requests and
  // replies on pipes. `threads` becomes its thread budget: EYEHAND_THREADS (the learner's
  // pools), LP_NUM_THREADS (llvmpipe's rasteriser threads, read when the EGL context is
  // made) and OPENCV_FOR_THREADS_NUM, each unless already set. The worker dies with this
  // process (kill -9 included). Throws std::runtime_error when it cannot be started.
  static std::unique_ptr<Worker> start(const std::filesystem::path& program, const std::vector<std::string>& args,
                                       int threads);
  ~Worker();  // kills (SIGKILL) and reaps a worker still running
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  pid_t pid() const { return pid_; }
  int reply_fd() const { return reply_fd_; }
  int points_started() const { return points_started_; }
  // Sends a point's command line; the log file must exist. Throws std::runtime_error when
  // the worker is gone.
  void submit(const std::vector<std::string>& argv, const std::filesystem::path& log);
  // After poll() found reply_fd() readable: the point's exit code, or std::nullopt when the
  // worker ended without answering (it is reaped; `wait_status` holds waitpid's status).
  // Reads nothing but one reply.
  std::optional<int> read_reply(int* wait_status);
  // Closes the requests and waits for the worker to end (it finishes no point in hand).
  void finish();

 private:
  Worker() = default;
  pid_t pid_ = -1;
  int request_fd_ = -1, reply_fd_ = -1;
  int points_started_ = 0;
  std::string pending_;  // reply bytes read past a line
};

}  // namespace eyehand::sweep
