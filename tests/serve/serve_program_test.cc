// `eyehand serve` as a user runs it: it prints where it serves, answers there, and Ctrl-C
// ends it with exit code 0, closing the page's streams and deactivating the rig.
#include "tests/serve/viewer_rig.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace eyehand::serve {
namespace {

// The program's output until `pattern` matches it, or "" after `timeout`.
std::string read_until(int fd, const std::regex& pattern, std::string& output, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::smatch m;
  while (!std::regex_search(output, m, pattern)) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return "";
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buf[4096];
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n <= 0) return "";
    output.append(buf, static_cast<std::size_t>(n));
  }
  return m.size() > 1 ? m[1].str() : m[0].str();
}

// The program started by the test: killed when a failed assertion leaves it running.
struct Child {
  pid_t pid = -1;
  ~Child() {
    if (pid > 0 && kill(pid, SIGKILL) == 0) waitpid(pid, nullptr, 0);
  }
};

TEST(ServeProgram, ServesUntilCtrlCThenClosesEveryStreamAndExitsCleanly) {
  eyehand::testing::TempDir dir("serve_program");
  const std::string rig = (dir.path() / "viewer.yaml").string();
  std::ofstream(rig) << testing::viewer_rig_yaml();
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  std::vector<std::string> args = {EYEHAND_PROGRAM, "serve", "--rig", rig, "--port", "0"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  Child child;
  const pid_t pid = child.pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(out[1], 1);
    dup2(out[1], 2);
    close(out[0]);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(out[1]);
  std::string output;
  const std::string port = read_until(out[0], std::regex("viewer: http://127\\.0\\.0\\.1:([0-9]+)/"), output, std::chrono::seconds(30));
  ASSERT_FALSE(port.empty()) << output;

  httplib::Client client("127.0.0.1", std::stoi(port));
  auto scene = client.Get("/api/scene");
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->status, 200);
  EXPECT_NE(scene->body.find("\"rig\":\"viewer_test\""), std::string::npos);
  std::atomic<bool> streaming{false};
  std::thread follower([&, port] {
    httplib::Client stream("127.0.0.1", std::stoi(port));
    stream.set_read_timeout(30, 0);
    stream.Get("/api/state", [&](const char*, std::size_t) { return streaming = true; });
  });
  for (int i = 0; i < 500 && !streaming; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(streaming);

  ASSERT_EQ(kill(pid, SIGINT), 0);
  const std::string stopped = read_until(out[0], std::regex("viewer stopped \\(Ctrl-C\\) after [0-9]+ ticks"), output, std::chrono::seconds(10));
  EXPECT_FALSE(stopped.empty()) << output;
  int status = -1;
  const pid_t ended = waitpid(pid, &status, 0);
  if (ended == pid) child.pid = -1;
  follower.join();  // its stream ended with the program
  ASSERT_EQ(ended, pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  close(out[0]);
}

}  // namespace
}  // namespace eyehand::serve
