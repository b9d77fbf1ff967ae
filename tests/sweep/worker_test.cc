// The sweep worker's two sides on their own: serve_points runs request after request
// with each one's output in its own log and answers with its exit code; Worker starts a
// process with the thread budget in its environment and sees it die without answering.
// The worker's process is /bin/sh speaking the same protocol, so what it reports comes
// from outside this code.
#include "model/core/thread_budget.h"
#include "tools/sweep/worker.h"

#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

namespace eyehand::sweep {
namespace worker_test {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class EnvVar {  // sets (or with nullptr unsets) a variable for a scope, then restores it
 public:
  EnvVar(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    value ? ::setenv(name, value, 1) : ::unsetenv(name);
  }
  ~EnvVar() { old_ ? ::setenv(name_, old_->c_str(), 1) : ::unsetenv(name_); }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class SweepWorker : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("eyehand_sweep_worker_" + std::to_string(::getpid()));
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST(ThreadBudget, EyehandThreadsSetsItAndAnythingButAPositiveCountIsIgnored) {
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  {
    EnvVar env(eyehand::kThreadBudgetVariable, "3");
    EXPECT_EQ(eyehand::thread_budget(), 3);
  }
  for (const char* ignored : {"0", "-2", "two", "3x", ""}) {
    EnvVar env(eyehand::kThreadBudgetVariable, ignored);
    EXPECT_EQ(eyehand::thread_budget(), hardware) << "'" << ignored << "'";
  }
  EnvVar env(eyehand::kThreadBudgetVariable, nullptr);
  EXPECT_EQ(eyehand::thread_budget(), hardware);
  EXPECT_EQ(threads_per_worker(1), hardware);
  EXPECT_EQ(threads_per_worker(hardware), 1);
  EXPECT_EQ(threads_per_worker(hardware * 4), 1) << "never below one thread";
}

// Two requests through real pipes: each one's output lands in its own log (not in the
// worker's own output), each exit code comes back in turn, and the requests' end is a
// clean 0; a line that is no request is 2.
TEST_F(SweepWorker, ServesRequestsInTurnWithEachOutputInItsLog) {
  int requests[2], replies[2];
  ASSERT_EQ(::pipe(requests), 0);
  ASSERT_EQ(::pipe(replies), 0);
  const fs::path log1 = root_ / "one.txt", log2 = root_ / "two.txt";
  std::ofstream(log1) << "";
  std::ofstream(log2) << "";
  const std::string text = "{\"argv\": [\"eyehand\", \"a\"], \"log\": \"" + log1.string() +
                           "\"}\n{\"argv\": [\"eyehand\", \"b\", \"c\"], \"log\": \"" + log2.string() + "\"}\n";
  ASSERT_EQ(::write(requests[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  ::close(requests[1]);
  int calls = 0;
  const int code = serve_points(
      [&](const std::vector<std::string>& argv) {
        ++calls;
        std::cout << "out of " << argv.back() << std::endl;  // before stderr, as in the expected logs
        std::fprintf(stderr, "err of %s\n", argv.back().c_str());
        return argv.size() == 2 ? 0 : 3;
      },
      requests[0], replies[1]);
  ::close(requests[0]);
  ::close(replies[1]);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(calls, 2);
  char buffer[64] = {};
  const ssize_t n = ::read(replies[0], buffer, sizeof buffer - 1);
  ::close(replies[0]);
  EXPECT_EQ(std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0), "0\n3\n");
  EXPECT_EQ(slurp(log1), "out of a\nerr of a\n");
  EXPECT_EQ(slurp(log2), "out of c\nerr of c\n");

  ASSERT_EQ(::pipe(requests), 0);
  ASSERT_EQ(::pipe(replies), 0);
  const std::string bad = "{\"argv\": []}\n";
  ASSERT_EQ(::write(requests[1], bad.data(), bad.size()), static_cast<ssize_t>(bad.size()));
  ::close(requests[1]);
  EXPECT_EQ(serve_points([](const std::vector<std::string>&) { return 0; }, requests[0], replies[1]), 2);
  for (int fd : {requests[0], replies[0], replies[1]}) ::close(fd);
}

// Waits (at most 10 s) for the worker's answer.
bool answered(const Worker& w) {
  pollfd fd{w.reply_fd(), POLLIN, 0};
  return ::poll(&fd, 1, 10000) == 1;
}

// The worker's environment holds the budget (set before it runs anything, so llvmpipe
// and OpenCV read it when they start), a variable already set is kept, and its answer is
// read back; a worker killed in the middle of a point reports its signal.
TEST_F(SweepWorker, StartsWithTheThreadBudgetAndReportsItsDeath) {
  EnvVar lp("LP_NUM_THREADS", nullptr), cv("OPENCV_FOR_THREADS_NUM", nullptr), own("EYEHAND_THREADS", "5");
  const fs::path env = root_ / "env.txt", log = root_ / "log.txt";
  std::ofstream(log) << "";
  const std::string script =
      "read -r line <&3; env | grep -E '^(LP_NUM_THREADS|OPENCV_FOR_THREADS_NUM|EYEHAND_THREADS)=' | sort > '" +
      env.string() + "'; echo 7 >&4; read -r line <&3; kill -9 $$";
  auto w = Worker::start("/bin/sh", {"-c", script}, 2);
  w->submit({"eyehand", "one"}, log);
  ASSERT_TRUE(answered(*w));
  int status = 0;
  EXPECT_EQ(w->read_reply(&status), std::optional<int>(7));
  EXPECT_EQ(slurp(env), "EYEHAND_THREADS=5\nLP_NUM_THREADS=2\nOPENCV_FOR_THREADS_NUM=2\n");
  EXPECT_EQ(w->points_started(), 1);
  w->submit({"eyehand", "two"}, log);
  ASSERT_TRUE(answered(*w));
  EXPECT_EQ(w->read_reply(&status), std::nullopt);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
}

}  // namespace worker_test
}  // namespace eyehand::sweep
