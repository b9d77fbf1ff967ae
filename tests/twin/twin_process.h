// `eyehand twin` as a child process of a test: started in a process group of its own,
// ready when its rig file is in place, and stopped (SIGTERM, then SIGKILL) when the
// object goes, however the test ends.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace eyehand::testing {

class TwinProcess {
 public:
  TwinProcess(const std::filesystem::path& out, const std::filesystem::path& log, std::vector<std::string> extra = {})
      : out_(out), log_(log) {
    std::vector<std::string> args{EYEHAND_PROGRAM, "twin", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      setpgid(0, 0);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0) _exit(126);
      dup2(fd, 1);
      dup2(fd, 2);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(EYEHAND_PROGRAM, argv.data());
      _exit(127);
    }
    setpgid(pid_, pid_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while (!std::filesystem::exists(out / "twin.yaml")) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        throw std::runtime_error("eyehand twin ended before it was ready:\n" + log_text());
      }
      if (std::chrono::steady_clock::now() > deadline) throw std::runtime_error("eyehand twin not ready in 2 minutes:\n" + log_text());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  ~TwinProcess() {
    if (pid_ > 0) {
      ::kill(-pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  TwinProcess(const TwinProcess&) = delete;
  TwinProcess& operator=(const TwinProcess&) = delete;

  std::filesystem::path rig_file() const { return out_ / "twin.yaml"; }

  // SIGTERM, as Ctrl-C would; the exit code (128 + signal when it had to be killed).
  int stop(std::chrono::seconds grace = std::chrono::seconds(20)) {
    if (pid_ <= 0) return -1;
    ::kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) != pid_) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(-pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        pid_ = -1;
        return 128 + SIGKILL;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  std::string log_text() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::filesystem::path out_, log_;
  pid_t pid_ = -1;
};

}  // namespace eyehand::testing
