// A sweep on a Slurm cluster: one `sbatch --array` job whose tasks each run a chunk of
// consecutive points with `eyehand sweep run-point DIR --task T`, under the same rules as a
// local run (finished points skipped, half-written ones redone), so a preempted, requeued
// or timed-out task, or a second submission, only does what is missing.
#pragma once

#include "tools/sweep/points.h"

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::sweep {

// The points array task `task` runs: [task * k, (task + 1) * k) of the manifest's order.
std::vector<Point> task_points(const SweepManifest& manifest, int task);
int task_count(const SweepManifest& manifest);
// The tasks that still have a point neither done nor failed (nor, with retry_failed, failed).
std::vector<int> unfinished_tasks(const std::filesystem::path& dir, const SweepManifest& manifest, bool retry_failed);
// "0-3,5,7-9"
std::string array_spec(const std::vector<int>& tasks);

// The batch script; `dir` and `program` are absolute.
std::string sbatch_script(const std::filesystem::path& dir, const std::filesystem::path& program,
                          const SweepManifest& manifest, const std::vector<int>& tasks, bool retry_failed);

// Writes the script to DIR/slurm/sweep.sbatch and submits it with `sbatch --parsable`;
// returns the job id. Throws std::runtime_error with sbatch's own message when it fails.
std::string submit(const std::filesystem::path& dir, const std::string& script);

}  // namespace eyehand::sweep
