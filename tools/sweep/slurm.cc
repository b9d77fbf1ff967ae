#include "tools/sweep/slurm.h"

#include "model/core/atomic_file.h"
#include "tools/protocols/child_process.h"
#include "tools/sweep/point_run.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <sstream>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// What goes into a "#SBATCH --key=VALUE" line: sbatch reads the line up to its end, and a
// space, quote or line break would end the value or start a new script line.
void check_sbatch_value(const std::string& field, const std::string& value) {
  for (char c : value) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_.:,+-/=@%", c);
    if (!plain || c == '\0')
      throw std::invalid_argument(field + " = '" + value + "': only letters, digits and _.:,+-/=@% can go into an sbatch script");
  }
}

// A path in the script's comment and --output lines (the exec line quotes it): a line
// break there would start a script line of its own.
void check_sbatch_path(const std::string& field, const fs::path& path) {
  const std::string s = path.string();
  if (s.find_first_of("\r\n") != std::string::npos || s.find('\0') != std::string::npos)
    throw std::invalid_argument(field + " '" + s + "' holds a line break: it cannot go into an sbatch script");
}

}  // namespace

int task_count(const SweepManifest& m) {
  const int k = m.slurm.points_per_task;
  return static_cast<int>((m.points.size() + k - 1) / k);
}

std::vector<Point> task_points(const SweepManifest& m, int task) {
  if (task < 0 || task >= task_count(m))
    throw std::invalid_argument("array task " + std::to_string(task) + " is outside 0.." + std::to_string(task_count(m) - 1));
  const std::size_t k = m.slurm.points_per_task;
  const std::size_t begin = task * k, end = std::min(m.points.size(), begin + k);
  return {m.points.begin() + begin, m.points.begin() + end};
}

std::vector<int> unfinished_tasks(const fs::path& dir, const SweepManifest& m, bool retry_failed) {
  std::vector<int> tasks;
  for (int t = 0; t < task_count(m); ++t)
    for (const auto& p : task_points(m, t)) {
      const PointState s = point_state(dir, p.id);
      if (s == PointState::done || (s == PointState::failed && !retry_failed)) continue;
      tasks.push_back(t);
      break;
    }
  return tasks;
}

std::string array_spec(const std::vector<int>& tasks) {
  std::string s;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    s += (s.empty() ? "" : ",") + std::to_string(tasks[i]) + (j > i ? "-" + std::to_string(tasks[j]) : "");
    i = j + 1;
  }
  return s;
}

std::string sbatch_script(const fs::path& dir, const fs::path& program, const SweepManifest& m,
                          const std::vector<int>& tasks, bool retry_failed) {
  if (tasks.empty()) throw std::invalid_argument("no array task to submit: every point is finished");
  check_sbatch_value("slurm.partition", m.slurm.partition);
  check_sbatch_value("slurm.time", m.slurm.time);
  check_sbatch_value("slurm.memory", m.slurm.memory);
  // The experiment is one of the plan parser's known names (a space in "pointing
  // reproduce" included) and appears in a comment line only.
  check_sbatch_path("sweep folder", dir);
  std::ostringstream o;
  o << "#!/bin/bash\n";
  o << "# eyehand sweep: " << m.points.size() << " points of experiment '" << m.experiment << "', "
    << m.slurm.points_per_task << " per array task; folder " << dir.string() << "\n";
  o << "#SBATCH --job-name=eyehand-sweep\n";
  o << "#SBATCH --array=" << array_spec(tasks) << "\n";
  if (!m.slurm.partition.empty()) o << "#SBATCH --partition=" << m.slurm.partition << "\n";
  if (!m.slurm.time.empty()) o << "#SBATCH --time=" << m.slurm.time << "\n";
  if (!m.slurm.memory.empty()) o << "#SBATCH --mem=" << m.slurm.memory << "\n";
  o << "#SBATCH --cpus-per-task=" << m.slurm.cpus << "\n";
  o << "#SBATCH --ntasks=1\n";
  o << "#SBATCH --output=" << (dir / "slurm" / "%A_%a.out").string() << "\n";
  // A preempted task is requeued; run-point then redoes the point it left half-written.
  o << "#SBATCH --requeue\n";
  o << "set -euo pipefail\n";
  o << "exec " << shell_quote(program.string()) << " sweep run-point " << shell_quote(dir.string())
    << " --task \"$SLURM_ARRAY_TASK_ID\"" << (retry_failed ? " --retry-failed" : "") << "\n";
  return o.str();
}

std::string submit(const fs::path& dir, const std::string& script) {
  fs::create_directories(dir / "slurm");
  const fs::path file = dir / "slurm" / "sweep.sbatch";
  eyehand::write_file_atomic(file, script);
  const protocols::ChildResult c = protocols::run_program({"sbatch", "--parsable", file.string()});
  std::string out = c.output;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (!c.succeeded()) throw std::runtime_error("sbatch " + file.string() + " failed (" + c.describe() + "): " + out);
  // --parsable prints "jobid" or "jobid;cluster"; warnings may come first.
  const std::string last = out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1);
  const std::string id = last.substr(0, last.find(';'));
  if (id.empty() || !std::all_of(id.begin(), id.end(), ::isdigit))
    throw std::runtime_error("sbatch " + file.string() + " printed no job id: " + out);
  eyehand::write_file_atomic(dir / "slurm" / (id + ".job"), script);
  return id;
}

}  // namespace eyehand::sweep
