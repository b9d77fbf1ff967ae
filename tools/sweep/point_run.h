// Running one point: the `eyehand` program itself in a child process (its own rig, its
// own EGL context), inside DIR/points/<id>.partial/, renamed to DIR/points/<id>/ only when
// everything in it is written. A point folder without the `.partial` suffix is therefore
// complete; a `.partial` one is left over from a killed run and is redone.
//
//   DIR/points/<id>/config.yaml   what the point ran: experiment, settings, seed, rig, argv
//   DIR/points/<id>/log.txt       the child's standard output and error
//   DIR/points/<id>/run/          the subcommand's --out folder (report, figures, data)
//   DIR/points/<id>/metrics.json  the subcommand's metrics ({} when it writes none, or failed)
//   DIR/points/<id>/status.json   done or failed, exit status or signal, error, wall time
//   DIR/points/<id>.lock          flock'ed by the process running the point (kept: removing a
//                                 lock file while another process waits on it would race)
#pragma once

#include "tools/sweep/points.h"

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace eyehand::sweep {

enum class PointState { pending, partial, claimed, done, failed };
const char* state_name(PointState state);

// What the folders say; `claimed` when another live process holds the point's lock.
PointState point_state(const std::filesystem::path& dir, const std::string& id);

struct PointStatus {
  bool done = false;     // false: failed
  int exit_status = -1;  // the child's exit code, -1 when it died of a signal
  int signal = 0;        // the signal that ended it, 0 if none
  std::string error;     // empty when done
  double wall_s = 0;
  std::string host;
};
// Reads DIR/points/<id>/status.json; throws std::runtime_error naming the file.
PointStatus read_point_status(const std::filesystem::path& dir, const std::string& id);
// The same on status.json's text; `label` starts every message (std::runtime_error).
PointStatus parse_point_status(const std::string& text, const std::string& label);

// One point in flight. Owns the point's lock and the child: destroying a run that was not
// finished kills the child (SIGKILL) and reaps it, leaving the `.partial` folder to be redone.
class PointRun {
 public:
  // Claims the point and starts the child; std::nullopt when another process holds it.
  // `program` is the eyehand executable. Throws std::runtime_error on I/O errors.
  static std::unique_ptr<PointRun> start(const std::filesystem::path& dir, const ExperimentSpec& experiment,
                                         const Point& point, const std::filesystem::path& program);
  ~PointRun();
  PointRun(const PointRun&) = delete;
  PointRun& operator=(const PointRun&) = delete;

  pid_t pid() const { return pid_; }
  const Point& point() const { return point_; }
  // The child ended with `wait_status` (from waitpid): records the outcome and completes
  // the folder by rename. Returns what was recorded.
  PointStatus finish(int wait_status);

 private:
  PointRun(const std::filesystem::path& dir, const ExperimentSpec& experiment, const Point& point, int lock_fd);
  std::filesystem::path dir_, partial_, final_;
  const ExperimentSpec& experiment_;
  Point point_;
  int lock_fd_ = -1;
  pid_t pid_ = -1;
  double start_s_ = 0;
};

// Starts and waits for one point (used by Slurm array tasks). std::nullopt when another
// process holds the point.
std::optional<PointStatus> run_point(const std::filesystem::path& dir, const ExperimentSpec& experiment,
                                     const Point& point, const std::filesystem::path& program);

}  // namespace eyehand::sweep
