#include "tools/sweep/local_runner.h"

#include "tools/sweep/point_run.h"
#include "tools/sweep/worker.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <memory>
#include <optional>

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
  if (options.points_per_worker < 0)
    throw std::invalid_argument("--points-per-worker must be 0 (no limit) or more, got " +
                                std::to_string(options.points_per_worker));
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
  const int threads = options.threads > 0 ? options.threads : threads_per_worker(options.jobs);
  // The sweep folder on the worker's command line: a look at the processes shows whose it is.
  const std::vector<std::string> worker_args{"sweep", "worker", dir.string()};
  struct Slot {
    std::unique_ptr<Worker> worker;
    std::unique_ptr<PointRun> run;  // the point the worker has in hand
  };
  std::vector<Slot> slots(static_cast<std::size_t>(options.jobs));
  auto running = [&] {
    return static_cast<int>(std::count_if(slots.begin(), slots.end(), [](const Slot& s) { return s.run != nullptr; }));
  };
  double finished_wall = 0;  // sum of this call's points' wall times, for the ETA
  auto draw = [&](bool final_line) {
    if (!options.progress) return;
    const int left = static_cast<int>(queue.size()) + running();
    double eta = NAN;
    if (counts.ran > 0) eta = finished_wall / counts.ran * left / options.jobs;
    else if (left == 0) eta = 0;
    std::printf("\r\033[K%s", progress_line(counts.total, counts.done + counts.failed, running(), counts.failed, eta).c_str());
    if (final_line) std::printf("\n");
    std::fflush(stdout);
  };
  auto record = [&](Slot& slot, int exit_status, int signal) {
    const PointStatus s = slot.run->finish(exit_status, signal);
    slot.run.reset();
    ++counts.ran;
    finished_wall += s.wall_s;
    if (s.done) ++counts.done;
    else ++counts.failed;
    draw(false);
  };
  auto last_draw = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  for (;;) {
    for (Slot& slot : slots) {
      while (!slot.run && !queue.empty()) {
        const Point* p = queue.front();
        queue.pop_front();
        auto run = PointRun::start(dir, experiment, *p, program);
        if (!run) {  // another process took it meanwhile
          ++counts.skipped_claimed;
          continue;
        }
        const bool spent = slot.worker && options.points_per_worker > 0 &&
                           slot.worker->points_started() >= options.points_per_worker;
        if (spent) slot.worker->finish();
        if (!slot.worker || spent) slot.worker = Worker::start(program, worker_args, threads);
        slot.worker->submit(run->argv(), run->log());
        slot.run = std::move(run);
      }
    }
    if (running() == 0) break;
    std::vector<pollfd> fds;
    std::vector<Slot*> polled;
    for (Slot& slot : slots) {
      if (!slot.run) continue;
      fds.push_back({slot.worker->reply_fd(), POLLIN, 0});
      polled.push_back(&slot);
    }
    const int ready = ::poll(fds.data(), fds.size(), 500);
    if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    for (std::size_t i = 0; ready > 0 && i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Slot& slot = *polled[i];
      int wait_status = 0;
      const std::optional<int> code = slot.worker->read_reply(&wait_status);
      if (code) {
        record(slot, *code, 0);
        continue;
      }
      slot.worker.reset();  // ended without answering: a fresh worker takes the next point
      if (WIFSIGNALED(wait_status)) record(slot, -1, WTERMSIG(wait_status));
      else record(slot, WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1, 0);
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw > std::chrono::milliseconds(500)) {
      draw(false);
      last_draw = now;
    }
  }
  for (Slot& slot : slots)
    if (slot.worker) slot.worker->finish();
  draw(true);
  return counts;
}

}  // namespace eyehand::sweep
