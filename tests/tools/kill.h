// Killing the eyehand program with SIGKILL at seeded moments of a run, and telling the
// files it leaves apart: temporary (being written, never read) or published.
#pragma once

#include "tests/temp_dir.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

namespace eyehand::testing {

// Any regular file under `dir`, temporary or published.
inline bool has_files(const std::filesystem::path& dir) {
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec)) return true;
  return false;
}

struct RunTimes {
  std::chrono::milliseconds total{0};
  std::chrono::milliseconds first_file{-1};  // when the first file appeared under `watch`; -1: never
};

// Runs eyehand with `args` (output to `log`, or discarded); kills it with SIGKILL after
// `kill_after` unless it ends first. Returns true when it was killed; throws when it
// ended by itself with a non-zero status (its log then says why). With `times`, records
// how long the run took and when a first file appeared under `watch`.
inline bool run_and_kill(const std::vector<std::string>& args, std::chrono::milliseconds kill_after,
                         const std::filesystem::path& log = "/dev/null", RunTimes* times = nullptr,
                         const std::filesystem::path& watch = {}) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    std::vector<char*> argv{const_cast<char*>(EYEHAND_PROGRAM)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) _exit(126);
    execv(EYEHAND_PROGRAM, argv.data());
    _exit(127);
  }
  const auto since_start = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
  };
  int status = 0;
  while (since_start() < kill_after) {
    if (waitpid(child, &status, WNOHANG) == child) {
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("eyehand " + args.front() + " failed by itself (see " + log.string() + ")");
      if (times) times->total = since_start();
      return false;
    }
    if (times && !watch.empty() && times->first_file.count() < 0 && has_files(watch)) times->first_file = since_start();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  return WIFSIGNALED(status);
}

// Times a whole run of `args` (and when its first file appears under `watch`); it must
// finish within five minutes.
inline RunTimes time_whole_run(const std::vector<std::string>& args, const std::filesystem::path& log,
                               const std::filesystem::path& watch = {}) {
  RunTimes times;
  if (run_and_kill(args, std::chrono::minutes(5), log, &times, watch))
    throw std::runtime_error("a whole run did not finish in 5 minutes");
  return times;
}

// `count` kill moments drawn from `seed`, uniformly in [from, to] of a run: bounds taken
// from a whole run timed first, so that they fall where meant however fast the machine is.
inline std::vector<std::chrono::milliseconds> kill_moments(std::uint64_t seed, int count, std::chrono::milliseconds from,
                                                           std::chrono::milliseconds to) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> at(static_cast<double>(from.count()), static_cast<double>(to.count()));
  std::vector<std::chrono::milliseconds> out;
  for (int i = 0; i < count; ++i) out.emplace_back(static_cast<long>(at(rng)));
  return out;
}

// A file still being written under its temporary name (rig/atomic_file.h's ".NAME.partial",
// the network writer's "NAME.tmp"): no reader ever opens it.
inline bool is_temporary(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  return (name.starts_with(".") && file.extension() == ".partial") || file.extension() == ".tmp";
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every published (not temporary) regular file under `dir`, relative to it.
inline std::vector<std::filesystem::path> published_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && !is_temporary(e.path())) out.push_back(std::filesystem::relative(e.path(), dir));
  return out;
}

// A CSV is whole: a header, then rows of as many fields, the last one ending in a newline.
inline bool csv_is_whole(const std::filesystem::path& file, std::string* why) {
  const std::string text = read_text(file);
  if (text.empty() || text.back() != '\n') return *why = "empty or not ending in a newline", false;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto fields = [](const std::string& l) { return 1 + std::count(l.begin(), l.end(), ','); };
  const auto width = fields(line);
  for (int row = 2; std::getline(in, line); ++row)
    if (fields(line) != width) return *why = "row " + std::to_string(row) + " has another number of fields", false;
  return true;
}

}  // namespace eyehand::testing
