// A sweep plan: one experiment, fixed settings, a grid and a list of settings, seeds and
// rigs, read from YAML. Every mistake is found before anything runs and reported as
// `FILE:LINE: KEY: problem`.
//
//   experiment: reproduce        # see experiments.h
//   settings: {quick: true}      # every point
//   grid: {neurons: [8, 10]}     # every combination of these values
//   list: [{sigma: 0.035}, {sigma: 0.05, eta: 0.1}]   # alternatives, crossed with the grid
//   seeds: [1, 2, 3]             # or {from: 1, count: 10}
//   rigs: [../rigs/sim.yaml]     # relative to the plan's folder; default: the default rig
//   slurm: {partition: debug, time: "00:30:00", memory: 2G, cpus: 2, points_per_task: 1}
#pragma once

#include "tools/sweep/experiments.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::sweep {

class PlanError : public std::runtime_error {
 public:
  PlanError(const std::string& file, int line, const std::string& key, const std::string& problem);
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  int line_;
  std::string key_;
};

// A setting's value, checked against its type. `text` is canonical: "true"/"false", the
// integer in decimal, the number as written in the plan, an absolute path.
struct Value {
  SettingType type = SettingType::boolean;
  std::string text;
  bool operator==(const Value&) const = default;
};
using Settings = std::map<std::string, Value>;

// The seeds one plan may list or count: more is a slip of the keyboard, not a sweep (and
// would fill memory before anything runs).
inline constexpr int kMaxSeeds = 100000;
// The points one plan may expand into, all its axes multiplied.
inline constexpr std::uint64_t kMaxPoints = 100000;

struct SlurmOptions {
  std::string partition;   // empty: the cluster's default partition
  std::string time;        // sbatch --time, e.g. "00:30:00"; empty: the partition's default
  std::string memory;      // sbatch --mem, e.g. "2G"; empty: the partition's default
  int cpus = 1;            // sbatch --cpus-per-task
  int points_per_task = 1; // points one array task runs, one after the other
};

struct Plan {
  std::string file;  // as given, for messages
  const ExperimentSpec* experiment = nullptr;
  Settings fixed;
  std::vector<std::pair<std::string, std::vector<Value>>> grid;  // plan order
  std::vector<Settings> list;                                    // empty: one empty entry
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> rigs;  // absolute paths
  SlurmOptions slurm;
  int list_line = 0;  // where `list` starts, for errors found when expanding
};

// Reads and checks a plan; relative paths are resolved against the plan's folder, and a
// plan without `rigs` gets `default_rig`. Throws PlanError.
Plan read_plan(const std::filesystem::path& file, const std::string& default_rig);
// The same from text; `label` names it in messages, `base_dir` resolves relative paths.
Plan parse_plan(const std::string& text, const std::string& label, const std::filesystem::path& base_dir,
                const std::string& default_rig);

}  // namespace eyehand::sweep
