// A plan's points: every combination of grid values, list entries, seeds and rigs, each
// with an id that depends only on what the point runs (experiment, settings, seed, rig), so
// the same point keeps its id and folder when a plan grows or is reordered.
#pragma once

#include "tools/sweep/plan.h"

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::sweep {

struct Point {
  std::string id;  // "p" + 16 hex digits; also the folder name under DIR/points/
  Settings settings;  // fixed, grid and list settings together
  std::uint64_t seed = 0;
  std::string rig;  // absolute path
};

// Grid x list x seeds x rigs, in that nesting (rigs outermost, seeds innermost). Throws
// PlanError when two entries describe the same point.
std::vector<Point> expand(const Plan& plan);

// The subcommand's arguments for a point (after the program name), writing into `out`.
std::vector<std::string> point_arguments(const ExperimentSpec& experiment, const Point& point,
                                         const std::filesystem::path& out);

// The names of the settings that take more than one value over the points, in the
// order they first appear ("rig" when the points use several rigs; never the seed).
std::vector<std::string> swept_settings(const std::vector<Point>& points);

// DIR/sweep.json: the experiment and every point, so `run-point`, `status` and `collect`
// work from any node that shares the folder, without the plan file.
struct SweepManifest {
  std::string experiment;
  std::string plan_file;  // absolute, for the record
  std::vector<Point> points;
  SlurmOptions slurm;
};
void write_manifest(const std::filesystem::path& dir, const SweepManifest& manifest);
// Throws std::runtime_error naming the file and what is wrong with it.
SweepManifest read_manifest(const std::filesystem::path& dir);
// The same on sweep.json's text; `label` starts every message (std::runtime_error).
SweepManifest parse_manifest(const std::string& text, const std::string& label);

}  // namespace eyehand::sweep
