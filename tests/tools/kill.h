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

// Regular files under `dir`, temporary or published, last written at or after `since`.
inline int files_written_since(const std::filesystem::path& dir, std::filesystem::file_time_type since) {
  int n = 0;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::recursive_directory_iterator();
       it.increment(ec)) {
    std::error_code gone;  // a temporary file may be renamed between listing and asking
    if (it->is_regular_file(gone) && std::filesystem::last_write_time(it->path(), gone) >= since && !gone) ++n;
  }
  return n;
}

// The last `bytes` of a file: what a run that failed said last (its log is in a temporary
// folder that the test removes, so the failure message has to carry it).
inline std::string file_tail(const std::filesystem::path& file, std::size_t bytes) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  return s.size() > bytes ? "..." + s.substr(s.size() - bytes) : s;
}

struct RunTimes {
  std::chrono::milliseconds total{0};
  std::chrono::milliseconds first_file{-1};  // when the first file appeared under `watch`; -1: never
};

// When to kill a run: after `after`, or as soon as `files` files (of this run: written
// since it started) are under `watch`, then `then` later. Whichever comes first.
struct KillAt {
  std::chrono::milliseconds after = std::chrono::minutes(5);
  std::filesystem::path watch;
  int files = 0;  // 0: not on files
  std::chrono::milliseconds then{0};

  static KillAt moment(std::chrono::milliseconds after) {
    KillAt at;
    at.after = after;
    return at;
  }
  static KillAt on_files(const std::filesystem::path& watch, int files, std::chrono::milliseconds then) {
    KillAt at;
    at.watch = watch, at.files = files, at.then = then;
    return at;
  }
};

// Runs eyehand with `args` (output to `log`, or discarded) and kills it with SIGKILL at
// `at` unless it ends first. Returns true when it was killed; throws when it ended by
// itself with a non-zero status (its log then says why). With `times`, records how long
// the run took and when a first file appeared under `at.watch`.
inline bool run_and_kill(const std::vector<std::string>& args, const KillAt& at, const std::filesystem::path& log = "/dev/null",
                         RunTimes* times = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  const auto written_since = std::filesystem::file_time_type::clock::now() - std::chrono::milliseconds(1);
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
  auto deadline = at.after;
  bool files_seen = false;
  int status = 0;
  while (since_start() < deadline) {
    if (waitpid(child, &status, WNOHANG) == child) {
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("eyehand " + args.front() + " failed by itself (status " + std::to_string(status) +
                                 "); " + log.string() + " ends:\n" + file_tail(log, 3000));
      if (times) times->total = since_start();
      return false;
    }
    if (!at.watch.empty() && (times || (at.files > 0 && !files_seen))) {
      const int n = files_written_since(at.watch, written_since);
      if (times && times->first_file.count() < 0 && n > 0) times->first_file = since_start();
      if (at.files > 0 && !files_seen && n >= at.files) files_seen = true, deadline = std::min(deadline, since_start() + at.then);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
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
  KillAt at;
  at.watch = watch;
  if (run_and_kill(args, at, log, &times)) throw std::runtime_error("a whole run did not finish in 5 minutes");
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

// A file still being written under its temporary name (model/core/atomic_file.h's ".NAME.partial",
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
