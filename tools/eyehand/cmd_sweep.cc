// eyehand sweep: batch training. A plan (YAML) expands into points, each run as a child
// `eyehand` process, locally with --jobs workers or as a Slurm job array; status and
// collect read the sweep folder from any machine that shares it.
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"
#include "tools/sweep/collect.h"
#include "tools/sweep/local_runner.h"
#include "tools/sweep/plan.h"
#include "tools/sweep/slurm.h"
#include "tools/sweep/worker.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>

namespace eyehand::cli {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string plan, out;
  int jobs = 1;
  int points_per_worker = 0;
  bool retry_failed = false;
  bool slurm = false, dry_run = false;
  std::optional<std::string> partition, time, memory;
  std::optional<int> cpus, points_per_task;
  std::string dir;  // status / collect / run-point
  int task = -1;
};

// Local points run this very executable through /proc/self/exe, so a sweep keeps running
// the build it started with even when the file is rebuilt meanwhile. Slurm tasks need the
// file's path.
const fs::path kThisProgram = "/proc/self/exe";
fs::path this_program_path() { return fs::read_symlink(kThisProgram); }

void collect_results(const fs::path& dir) {
  const auto records = sweep::gather(dir);
  sweep::write_index(dir, records);
  sweep::write_summary(dir, records);
}

int run_plan(const SweepOptions& o) {
  sweep::Plan plan = sweep::read_plan(o.plan, default_rig_path());
  if (o.partition) plan.slurm.partition = *o.partition;
  if (o.time) plan.slurm.time = *o.time;
  if (o.memory) plan.slurm.memory = *o.memory;
  if (o.cpus) plan.slurm.cpus = *o.cpus;
  if (o.points_per_task) plan.slurm.points_per_task = *o.points_per_task;
  sweep::SweepManifest manifest{plan.experiment->name, fs::absolute(o.plan).string(), sweep::expand(plan), plan.slurm};
  const fs::path dir = fs::absolute(o.out);
  std::error_code ec;
  if (fs::exists(dir / "sweep.json")) {
    const auto previous = sweep::read_manifest(dir);
    if (previous.experiment != manifest.experiment)
      throw std::runtime_error((dir / "sweep.json").string() + ": this folder holds a sweep of experiment '" +
                               previous.experiment + "', the plan runs '" + manifest.experiment + "': use another --out");
    if (previous.plan_file != manifest.plan_file)
      throw std::runtime_error((dir / "sweep.json").string() + ": this folder holds a sweep of the plan '" + previous.plan_file +
                               "', not of '" + manifest.plan_file + "': use another --out");
  } else if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    // Resuming is for a sweep's own folder; anything else would be mixed with its points.
    throw std::runtime_error("--out '" + dir.string() + "': the folder is not empty and holds no sweep (no sweep.json): choose "
                             "a new or empty folder, or the folder of a sweep of this plan to resume it");
  }
  if (o.slurm && o.dry_run) {
    // Nothing is written: the script as it would be submitted for a fresh folder or what is left.
    std::vector<int> tasks;
    if (fs::exists(dir / "sweep.json")) tasks = sweep::unfinished_tasks(dir, manifest, o.retry_failed);
    else for (int t = 0; t < sweep::task_count(manifest); ++t) tasks.push_back(t);
    if (tasks.empty()) {
      std::printf("every point is finished; nothing to submit\n");
      return 0;
    }
    std::cout << sweep::sbatch_script(dir, this_program_path(), manifest, tasks, o.retry_failed);
    return 0;
  }
  fs::create_directories(dir);
  sweep::write_manifest(dir, manifest);
  if (o.slurm) {
    const auto tasks = sweep::unfinished_tasks(dir, manifest, o.retry_failed);
    if (tasks.empty()) {
      std::printf("every point is finished; nothing to submit\n");
      collect_results(dir);
      return 0;
    }
    const std::string id = sweep::submit(dir, sweep::sbatch_script(dir, this_program_path(), manifest, tasks, o.retry_failed));
    std::printf("submitted job %s: %zu array task(s) for %zu points; `eyehand sweep status %s`, then `eyehand sweep collect %s`\n",
                id.c_str(), tasks.size(), manifest.points.size(), dir.c_str(), dir.c_str());
    return 0;
  }
  if (o.dry_run) {
    for (const auto& p : manifest.points) {
      std::printf("%s", p.id.c_str());
      for (const auto& a : sweep::point_arguments(*plan.experiment, p, dir / "points" / p.id / "run")) std::printf(" %s", a.c_str());
      std::printf("\n");
    }
    return 0;
  }
  sweep::LocalOptions local;
  local.jobs = o.jobs;
  local.points_per_worker = o.points_per_worker;
  local.retry_failed = o.retry_failed;
  local.progress = ::isatty(STDOUT_FILENO);
  const auto counts = sweep::run_points(dir, *plan.experiment, manifest.points, kThisProgram, local);
  collect_results(dir);
  std::printf("sweep: %d points, %d done, %d failed, %d run now%s; %s, %s\n", counts.total, counts.done, counts.failed, counts.ran,
              counts.skipped_claimed ? (", " + std::to_string(counts.skipped_claimed) + " held by another process").c_str() : "",
              (dir / "index.csv").c_str(), (dir / "summary.md").c_str());
  return counts.failed || counts.skipped_claimed ? 1 : 0;
}

int run_task(const SweepOptions& o) {
  const fs::path dir = fs::absolute(o.dir);
  const auto manifest = sweep::read_manifest(dir);
  const auto points = sweep::task_points(manifest, o.task);
  sweep::LocalOptions local;
  local.retry_failed = o.retry_failed;
  local.points_per_worker = o.points_per_worker;
  const auto counts = sweep::run_points(dir, *sweep::find_experiment(manifest.experiment), points, kThisProgram, local);
  std::printf("array task %d: %d points, %d done, %d failed, %d run now\n", o.task, counts.total, counts.done, counts.failed,
              counts.ran);
  return counts.skipped_claimed ? 1 : 0;
}

EYEHAND_REGISTER_COMMAND(
    "sweep", "batch training: run a plan's points locally (--jobs N) or on Slurm (--slurm); status, collect",
    [](CLI::App& app) -> std::function<int()> {
      auto o = std::make_shared<SweepOptions>();
      app.add_option("plan", o->plan, "sweep plan (YAML): experiment, settings, grid, list, seeds, rigs, slurm")
          ->check(CLI::ExistingFile);
      app.add_option("--out", o->out, "sweep folder: points/, sweep.json, index.csv, summary.md, figures/");
      app.add_option("--jobs", o->jobs, "points run at once on this machine")->check(integer_in(1, 1024))->capture_default_str();
      app.add_option("--points-per-worker", o->points_per_worker,
                     "points a worker process runs in turn before a fresh one starts (0: no limit; 1: a process "
                     "per point); results are the same either way")
          ->check(integer_in(0, 1000000))
          ->capture_default_str();
      app.add_flag("--retry-failed", o->retry_failed, "run failed points again (finished points are always kept)");
      app.add_flag("--slurm", o->slurm, "submit an sbatch job array instead of running here");
      app.add_flag("--dry-run", o->dry_run, "print the sbatch script (with --slurm) or each point's command; write nothing");
      app.add_option("--partition", o->partition, "Slurm partition (overrides the plan's slurm.partition)");
      app.add_option("--time", o->time, "Slurm time limit per array task, e.g. 00:30:00");
      app.add_option("--mem", o->memory, "Slurm memory per array task, e.g. 2G");
      app.add_option("--cpus", o->cpus, "Slurm CPUs per array task")->check(integer_in(1, 1024));
      app.add_option("--points-per-task", o->points_per_task, "points one array task runs in turn")->check(integer_in(1, 1'000'000));
      CLI::App* status = app.add_subcommand("status", "points done, running, failed and pending in a sweep folder");
      status->add_option("dir", o->dir, "sweep folder")->required()->check(CLI::ExistingDirectory);
      CLI::App* collect_cmd = app.add_subcommand("collect", "write index.csv, summary.md and figures of a sweep folder");
      collect_cmd->add_option("dir", o->dir, "sweep folder")->required()->check(CLI::ExistingDirectory);
      CLI::App* task = app.add_subcommand("run-point", "run one array task's points (what --slurm submits)");
      task->add_option("dir", o->dir, "sweep folder")->required()->check(CLI::ExistingDirectory);
      task->add_option("--task", o->task, "array task index (SLURM_ARRAY_TASK_ID)")->required()->check(integer_in(0, 100'000'000));
      task->add_flag("--retry-failed", o->retry_failed, "run failed points again");
      // The process the local runner starts for its points (tools/sweep/worker.h). Not for
      // typing; DIR only names the sweep it serves.
      CLI::App* worker = app.add_subcommand("worker", "")->group("");
      worker->add_option("dir", o->dir, "sweep folder served");
      return [o, status, collect_cmd, task, worker]() -> int {
        try {
          if (worker->parsed()) {
            return sweep::serve_points([](const std::vector<std::string>& argv) { return run_command_line(argv); },
                                       sweep::kWorkerRequestFd, sweep::kWorkerReplyFd);
          }
          if (status->parsed()) {
            const auto records = sweep::gather(o->dir);
            std::cout << sweep::status_text(records);
            return records.count(sweep::PointState::done) + records.count(sweep::PointState::failed) ==
                           static_cast<int>(records.points.size())
                       ? 0
                       : 3;
          }
          if (collect_cmd->parsed()) {
            collect_results(o->dir);
            const auto records = sweep::gather(o->dir);
            std::cout << sweep::status_text(records) << "index: " << (fs::path(o->dir) / "index.csv").string()
                      << "\nsummary: " << (fs::path(o->dir) / "summary.md").string() << "\n";
            return 0;
          }
          if (task->parsed()) return run_task(*o);
          if (o->plan.empty()) throw std::runtime_error("sweep: give a plan file (or one of status, collect, run-point)");
          if (o->out.empty()) throw std::runtime_error("sweep: --out DIR is required with a plan");
          return run_plan(*o);
        } catch (const sweep::PlanError& e) {
          std::cerr << e.what() << "\n";
          return 2;
        }
      };
    });

}  // namespace
}  // namespace eyehand::cli
