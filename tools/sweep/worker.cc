#include "tools/sweep/worker.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <thread>

namespace eyehand::sweep {
namespace {

std::string errno_text(const std::string& what) { return what + ": " + std::strerror(errno); }

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void flush_all() {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
}

// Runs one request with standard output and error in its log; the exit code.
int run_request(const CommandRunner& run, const std::vector<std::string>& argv, const std::string& log) {
  flush_all();
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (log_fd < 0) {
    std::fprintf(stderr, "eyehand sweep worker: %s\n", errno_text("cannot open " + log).c_str());
    return 127;
  }
  const int saved_out = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 10);
  const int saved_err = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 10);
  ::dup2(log_fd, STDOUT_FILENO);
  ::dup2(log_fd, STDERR_FILENO);
  ::close(log_fd);
  int code = 1;
  try {
    code = run(argv);
  } catch (const std::exception& e) {  // run_command_line catches its own; this is a last guard
    std::cerr << "eyehand: error: " << e.what() << "\n";
  }
  flush_all();
  ::dup2(saved_out, STDOUT_FILENO);
  ::dup2(saved_err, STDERR_FILENO);
  ::close(saved_out);
  ::close(saved_err);
  return code;
}

}  // namespace

int threads_per_worker(int jobs) {
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, hardware / std::max(1, jobs));
}

int serve_points(const CommandRunner& run, int request_fd, int reply_fd) {
  std::string buffer;
  char chunk[4096];
  for (;;) {
    const std::size_t newline = buffer.find('\n');
    if (newline == std::string::npos) {
      const ssize_t n = ::read(request_fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return buffer.empty() ? 0 : 2;
      buffer.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    const std::string line = buffer.substr(0, newline);
    buffer.erase(0, newline + 1);
    std::vector<std::string> argv;
    std::string log;
    try {
      const auto request = nlohmann::json::parse(line);
      argv = request.at("argv").get<std::vector<std::string>>();
      log = request.at("log").get<std::string>();
      if (argv.empty()) throw std::runtime_error("empty argv");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "eyehand sweep worker: unreadable request '%s': %s\n", line.c_str(), e.what());
      return 2;
    }
    const int code = run_request(run, argv, log);
    if (!write_all(reply_fd, std::to_string(code) + "\n")) return 2;  // the sweep is gone
  }
}

std::unique_ptr<Worker> Worker::start(const std::filesystem::path& program, const std::vector<std::string>& args,
                                      int threads) {
  int requests[2], replies[2];
  if (::pipe2(requests, O_CLOEXEC) != 0) throw std::runtime_error(errno_text("pipe"));
  if (::pipe2(replies, O_CLOEXEC) != 0) {
    ::close(requests[0]);
    ::close(requests[1]);
    throw std::runtime_error(errno_text("pipe"));
  }
  std::vector<std::string> argv_text{program.string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string budget = std::to_string(std::max(1, threads));
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {requests[0], requests[1], replies[0], replies[1]}) ::close(fd);
    throw std::runtime_error(errno_text("fork"));
  }
  if (pid == 0) {
    // The worker dies with the sweep (kill -9 included), so a restarted sweep never races
    // an orphan still writing into a folder it is about to redo.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(125);
    // Out of the way of 3 and 4 first: a pipe may already sit on one of them.
    const int in = ::fcntl(requests[0], F_DUPFD_CLOEXEC, 10);
    const int out = ::fcntl(replies[1], F_DUPFD_CLOEXEC, 10);
    if (in < 0 || out < 0 || ::dup2(in, kWorkerRequestFd) < 0 || ::dup2(out, kWorkerReplyFd) < 0) ::_exit(126);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    // Before anything in the worker starts a thread: llvmpipe reads LP_NUM_THREADS when
    // the first context is made.
    for (const char* name : {"EYEHAND_THREADS", "LP_NUM_THREADS", "OPENCV_FOR_THREADS_NUM"}) ::setenv(name, budget.c_str(), 0);
    ::execv(argv[0], argv.data());
    const std::string msg = std::string("eyehand sweep: cannot run ") + argv[0] + ": " + std::strerror(errno) + "\n";
    [[maybe_unused]] auto n = ::write(STDERR_FILENO, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(requests[0]);
  ::close(replies[1]);
  std::unique_ptr<Worker> w(new Worker);
  w->pid_ = pid;
  w->request_fd_ = requests[1];
  w->reply_fd_ = replies[0];
  return w;
}

void Worker::submit(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  nlohmann::json request{{"argv", argv}, {"log", log.string()}};
  // A worker that died leaves a broken pipe: a write error here, not a SIGPIPE.
  struct sigaction ignore{}, old{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old);
  const bool sent = request_fd_ >= 0 && write_all(request_fd_, request.dump() + "\n");
  ::sigaction(SIGPIPE, &old, nullptr);
  if (!sent) throw std::runtime_error("sweep worker " + std::to_string(pid_) + " is gone: " + std::strerror(errno));
  ++points_started_;
}

std::optional<int> Worker::read_reply(int* wait_status) {
  char chunk[64];
  for (;;) {
    const std::size_t newline = pending_.find('\n');
    if (newline != std::string::npos) {
      const std::string line = pending_.substr(0, newline);
      pending_.erase(0, newline + 1);
      // The worker writes its point's exit code and a newline; anything else is a fault of
      // ours, named rather than read as 0 (a success) the way atoi would.
      int code = 0;
      const auto r = std::from_chars(line.data(), line.data() + line.size(), code);
      if (r.ec != std::errc{} || r.ptr != line.data() + line.size() || line.empty()) {
        throw std::runtime_error("sweep worker " + std::to_string(pid_) + " replied '" + line + "', not a point's exit code");
      }
      return code;
    }
    const ssize_t n = ::read(reply_fd_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n > 0) {
      pending_.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    // No reply: the worker ended in the middle of the point.
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (wait_status) *wait_status = st;
    return std::nullopt;
  }
}

void Worker::finish() {
  if (request_fd_ >= 0) ::close(request_fd_);
  request_fd_ = -1;
  if (pid_ > 0) {
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
}

Worker::~Worker() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
  }
  if (request_fd_ >= 0) ::close(request_fd_);
  if (reply_fd_ >= 0) ::close(reply_fd_);
}

}  // namespace eyehand::sweep
