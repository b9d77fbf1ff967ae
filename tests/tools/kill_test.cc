// `kill -9` at seeded random moments during `eyehand dump --record`: no output ever
// claims a completeness it lacks, and a rerun with --force starts cleanly and finishes.
#include "rig/recording.h"
#include "tests/tools/program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using eyehand::testing::TempDir;

// Runs eyehand with `args`; kills it with SIGKILL after `kill_after` unless it ends
// first. Returns true when it was killed.
bool run_and_kill(const std::vector<std::string>& args, std::chrono::milliseconds kill_after) {
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    std::vector<char*> argv{const_cast<char*>(EYEHAND_PROGRAM)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) _exit(126);
    execv(EYEHAND_PROGRAM, argv.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + kill_after;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(child, &status, WNOHANG) == child) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  return WIFSIGNALED(status);
}

// A dump folder claims completeness only with every frame it lists in place.
void expect_dump_honest(const fs::path& out) {
  const fs::path manifest = out / "manifest.json";
  if (!fs::exists(manifest)) return;  // not complete, and says nothing
  std::ifstream in(manifest);
  const auto m = nlohmann::json::parse(in);  // renamed into place whole: always parses
  if (!m.value("complete", false)) return;
  ASSERT_TRUE(fs::exists(out / "frames.csv"));
  for (int i = 0; i < m.at("frames").get<int>(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", i);
    EXPECT_TRUE(fs::exists(out / "left" / name)) << name;
    EXPECT_TRUE(fs::exists(out / "right" / name)) << name;
  }
}

// A recording is either refused as incomplete or reads whole.
void expect_recording_honest(const fs::path& rec) {
  if (!fs::exists(rec) || !eyehand::rig::recording_is_complete(rec)) {
    if (fs::exists(rec / "manifest.json")) EXPECT_THROW(eyehand::rig::RecordingReader{rec}, std::runtime_error);
    return;
  }
  eyehand::rig::RecordingReader reader(rec);
  EXPECT_FALSE(reader.frames().empty());
}

TEST(KillNine, DumpWithRecordingNeverClaimsWhatItLacksAndRerunsCleanly) {
  TempDir tmp;
  const std::string out = (tmp.path() / "dump").string(), rec = (tmp.path() / "rec").string();
  const std::vector<std::string> args{"dump", "--frames", "8", "--every", "2", "--force", "--out", out, "--record", rec};
  // The kill moments are seeded fractions of how long a whole run takes on this machine,
  // so they fall inside the run however fast the machine is.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_FALSE(run_and_kill(args, std::chrono::minutes(5))) << "a whole run did not finish";
  const auto whole = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
  std::mt19937_64 rng(20261216);  // a failure reproduces
  std::uniform_real_distribution<double> fraction(0.05, 0.9);
  int killed = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const auto ms = std::chrono::milliseconds(static_cast<long>(fraction(rng) * static_cast<double>(whole.count())));
    SCOPED_TRACE("killed after " + std::to_string(ms.count()) + " ms of a " + std::to_string(whole.count()) + " ms run");
    killed += run_and_kill(args, ms);
    expect_dump_honest(out);
    expect_recording_honest(rec);
  }
  EXPECT_GT(killed, 0) << "no run was interrupted: the moments are too late for this machine";
  // A rerun over the remains finishes and is complete.
  ASSERT_FALSE(run_and_kill(args, std::chrono::minutes(5))) << "the rerun did not finish";
  std::ifstream in(fs::path(out) / "manifest.json");
  EXPECT_TRUE(nlohmann::json::parse(in).value("complete", false));
  EXPECT_TRUE(eyehand::rig::recording_is_complete(rec));
  expect_dump_honest(out);
  expect_recording_honest(rec);
}

}  // namespace
