#include "tools/sweep/local_runner.h"

#include "tools/sweep/point_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <memory>
#include <thread>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

}  // namespace

std::string progress_line(int total, int finished, int running, int failed, double eta_s) {
  return std::to_string(finished) + "/" + std::to_string(total) + " done, " + std::to_string(running) + " running, " +
         std::to_string(failed) + " failed, ETA " + duration_text(eta_s);
}

RunCounts run_points(const fs::path& dir, const ExperimentSpec& experiment, const std::vector<Point>& points,
                     const fs::path& program, const LocalOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument("--jobs must be at least 1, got " + std::to_string(options.jobs));
  RunCounts counts;
  counts.total = static_cast<int>(points.size());
  std::deque<const Point*> queue;
  for (const auto& p : points) {
    const PointState s = point_state(dir, p.id);
    if (s == PointState::done) ++counts.done;
    else if (s == PointState::failed && !options.retry_failed) ++counts.failed;
    else if (s == PointState::claimed) ++counts.skipped_claimed;
    else queue.push_back(&p);
  }
  std::map<pid_t, std::unique_ptr<PointRun>> running;
  const auto t0 = std::chrono::steady_clock::now();
  double finished_wall = 0;  // sum of this call's points' wall times, for the ETA
  auto draw = [&](bool final_line) {
    if (!options.progress) return;
    const int left = static_cast<int>(queue.size() + running.size());
    double eta = NAN;
    if (counts.ran > 0) eta = finished_wall / counts.ran * left / options.jobs;
    else if (left == 0) eta = 0;
    std::printf("\r\033[K%s", progress_line(counts.total, counts.done + counts.failed, static_cast<int>(running.size()),
                                            counts.failed, eta).c_str());
    if (final_line) std::printf("\n");
    std::fflush(stdout);
  };
  auto last_draw = t0 - std::chrono::seconds(1);
  while (!queue.empty() || !running.empty()) {
    while (!queue.empty() && static_cast<int>(running.size()) < options.jobs) {
      const Point* p = queue.front();
      queue.pop_front();
      auto run = PointRun::start(dir, experiment, *p, program);
      if (!run) {  // another process took it meanwhile
        ++counts.skipped_claimed;
        continue;
      }
      const pid_t pid = run->pid();
      running.emplace(pid, std::move(run));
    }
    if (running.empty()) break;
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, WNOHANG);
    if (pid < 0 && errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    auto it = pid > 0 ? running.find(pid) : running.end();
    if (it != running.end()) {
      const PointStatus s = it->second->finish(st);
      running.erase(it);
      ++counts.ran;
      finished_wall += s.wall_s;
      if (s.done) ++counts.done;
      else ++counts.failed;
      draw(false);
      continue;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw > std::chrono::milliseconds(500)) {
      draw(false);
      last_draw = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  draw(true);
  return counts;
}

}  // namespace eyehand::sweep
