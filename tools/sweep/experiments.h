// The experiments a sweep can run: each is an `eyehand` subcommand, the settings it takes
// (their type and command-line flag), the file its metrics land in and the key metrics
// that go into the index, with the paper's number where the paper has one.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace eyehand::sweep {

enum class SettingType { boolean, integer, real, path };

struct SettingSpec {
  std::string name;  // as written in a plan
  SettingType type;
  std::string flag;  // the subcommand's option; a boolean setting passes it when true
  std::string help;
};

struct KeyMetric {
  std::string column;        // index.csv column
  std::string json_pointer;  // into the experiment's metrics file, e.g. "/stage1/he/rmse_deg/0"
  std::string unit;
  std::optional<double> paper;  // the paper's number (its real robot), a reference line
};

struct ExperimentSpec {
  std::string name;                  // as written in a plan: "reproduce", "pointing reproduce", ...
  std::vector<std::string> command;  // argv after the program: {"pointing", "reproduce"}
  std::vector<SettingSpec> settings;
  std::vector<std::string> required;  // settings every point must have (e.g. networks)
  std::string metrics_file;           // written by the subcommand into its --out folder
  std::vector<KeyMetric> key_metrics;
  // Key metrics compared histogram-equalised against uniform, pairwise (same joint, stage).
  std::vector<std::pair<std::string, std::string>> he_vs_uniform;

  const SettingSpec* setting(const std::string& name) const;  // nullptr when unknown
};

// Every experiment, in the order help texts list them.
const std::vector<ExperimentSpec>& experiments();
// nullptr when `name` names none.
const ExperimentSpec* find_experiment(const std::string& name);
// "reproduce, pointing reproduce, ..." for error messages.
std::string experiment_names();
const char* type_name(SettingType type);

}  // namespace eyehand::sweep
