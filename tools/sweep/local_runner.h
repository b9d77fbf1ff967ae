// Runs a sweep's points on this machine with N worker processes (tools/sweep/worker.h),
// each running point after point in itself, skipping finished points, and draws a
// progress line when standard output is a terminal.
#pragma once

#include "tools/sweep/points.h"

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::sweep {

struct LocalOptions {
  int jobs = 1;              // workers running at once
  // Points a worker process runs before a fresh one takes over (0: no limit; 1: one
  // process per point, as a sweep ran before workers).
  int points_per_worker = 0;
  // Threads each point may use (0: the hardware threads shared out over `jobs`).
  int threads = 0;
  bool retry_failed = false; // run failed points again (finished ones are always skipped)
  bool progress = false;     // the progress line (callers pass isatty(stdout))
};

struct RunCounts {
  int total = 0, done = 0, failed = 0, skipped_claimed = 0;  // claimed: another process has it
  int ran = 0;  // points this call ran (the rest were finished before)
};

// Runs the given points of the sweep in `dir` through workers `program sweep worker DIR`.
// Throws std::runtime_error on I/O errors (a point that fails is recorded and counted, not
// thrown; a worker that dies fails its point and a fresh one takes the next).
RunCounts run_points(const std::filesystem::path& dir, const ExperimentSpec& experiment,
                     const std::vector<Point>& points, const std::filesystem::path& program,
                     const LocalOptions& options);

// "3/10 done, 2 running, 1 failed, ETA 1m20s"
std::string progress_line(int total, int finished, int running, int failed, double eta_s);

}  // namespace eyehand::sweep
