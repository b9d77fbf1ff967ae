// Running one point: the `eyehand` command line of the point, run by a worker process
// (tools/sweep/worker.h) inside DIR/points/<id>.partial/, renamed to DIR/points/<id>/ only
// when everything in it is written. A point folder without the `.partial` suffix is therefore
// complete; a `.partial` one is left over from a killed run and is redone.
//
//   DIR/points/<id>/config.yaml   what the point ran: experiment, settings, seed, rig, argv
//   DIR/points/<id>/log.txt       the point's standard output and error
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
#include <vector>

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

// One point in flight. Owns the point's lock; the worker that runs its command line is
// the runner's. A run destroyed unfinished leaves its `.partial` folder to be redone.
class PointRun {
 public:
  // Claims the point and prepares its folder (config.yaml, an empty log.txt); std::nullopt
  // when another process holds it. `program` is the eyehand executable the command line
  // names. Throws std::runtime_error on I/O errors.
  static std::unique_ptr<PointRun> start(const std::filesystem::path& dir, const ExperimentSpec& experiment,
                                         const Point& point, const std::filesystem::path& program);
  ~PointRun();
  PointRun(const PointRun&) = delete;
  PointRun& operator=(const PointRun&) = delete;

  const Point& point() const { return point_; }
  // The point's command line (argv[0] the program) and the log its output goes to.
  const std::vector<std::string>& argv() const { return argv_; }
  std::filesystem::path log() const { return partial_ / "log.txt"; }
  // The command ended with `exit_status`, or was killed by `signal` (then exit_status is
  // -1): records the outcome and completes the folder by rename. Returns what was recorded.
  PointStatus finish(int exit_status, int signal = 0);

 private:
  PointRun(const std::filesystem::path& dir, const ExperimentSpec& experiment, const Point& point, int lock_fd);
  std::filesystem::path dir_, partial_, final_;
  const ExperimentSpec& experiment_;
  Point point_;
  std::vector<std::string> argv_;
  int lock_fd_ = -1;
  double start_s_ = 0;
};

}  // namespace eyehand::sweep
