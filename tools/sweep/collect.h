// What a sweep folder holds, gathered from its point folders: DIR/index.csv (one row per
// point), DIR/summary.md with figures under DIR/figures/, and the status counts. Works from
// any machine that shares the folder: it reads only DIR/sweep.json and DIR/points/.
#pragma once

#include "tools/sweep/point_run.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::sweep {

struct PointRecord {
  Point point;
  PointState state = PointState::pending;
  std::optional<PointStatus> status;  // when done or failed
  std::map<std::string, double> metrics;  // key metric column -> value, when present
};

struct SweepRecords {
  const ExperimentSpec* experiment = nullptr;
  std::string plan_file;
  std::vector<PointRecord> points;
  int count(PointState s) const;
};

// Reads DIR/sweep.json and every point's status and metrics. Throws std::runtime_error
// naming the file that is unreadable.
SweepRecords gather(const std::filesystem::path& dir);

// "12 points: 9 done, 1 failed, 1 running, 1 pending" and one line per failed point.
std::string status_text(const SweepRecords& records);

// DIR/index.csv: id, every setting, seed, rig, status, exit_status, signal, wall_s, the key
// metrics (full precision, %.17g) and the error. Written through a temporary file.
void write_index(const std::filesystem::path& dir, const SweepRecords& records);

// DIR/summary.md and DIR/figures/*.png (gnuplot): mean and standard deviation over seeds of
// every key metric per combination of the other settings beside the paper's number; each
// key metric against each swept setting (every run, their mean, the paper's line); HE
// against uniform per seed where the experiment has both.
void write_summary(const std::filesystem::path& dir, const SweepRecords& records);

// Mean and sample standard deviation (n - 1; 0 for a single value).
struct MeanStd {
  double mean = 0, std = 0;
  int n = 0;
};
MeanStd mean_std(const std::vector<double>& values);

}  // namespace eyehand::sweep
