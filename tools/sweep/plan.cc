#include "tools/sweep/plan.h"

#include "model/input_file.h"
#include "rig/params.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

// Everything the parser needs to name a place in the plan.
struct Context {
  std::string label;
  fs::path base_dir;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& problem) const {
    throw PlanError(label, line_of(at), key, problem);
  }
};

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string scalar_text(const Context& c, const YAML::Node& node, const std::string& key, const char* expected) {
  if (!node.IsScalar()) c.fail(node, key, std::string("expected ") + expected + ", got a " + (node.IsMap() ? "map" : node.IsSequence() ? "list" : "null value"));
  return node.Scalar();
}

Value parse_value(const Context& c, const YAML::Node& node, const std::string& key, SettingType type) {
  const std::string text = scalar_text(c, node, key, type_name(type));
  const auto wrong = [&] { c.fail(node, key, "expected " + std::string(type_name(type)) + ", got '" + text + "'"); };
  Value v{type, ""};
  switch (type) {
    case SettingType::boolean: {
      bool b = false;
      if (!YAML::convert<bool>::decode(node, b)) wrong();
      v.text = b ? "true" : "false";
      break;
    }
    case SettingType::integer: {
      long long i = 0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), i);
      if (r.ec != std::errc() || r.ptr != text.data() + text.size()) wrong();
      v.text = std::to_string(i);
      break;
    }
    case SettingType::real: {
      double d = 0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), d);
      if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(d)) wrong();
      v.text = shortest(d);
      break;
    }
    case SettingType::path: {
      if (text.empty()) wrong();
      const fs::path p = fs::path(text).is_absolute() ? fs::path(text) : c.base_dir / text;
      std::error_code ec;
      if (!fs::exists(p, ec)) c.fail(node, key, "no such file or folder: " + p.string());
      v.text = fs::weakly_canonical(p).string();
      break;
    }
  }
  return v;
}

const SettingSpec& setting_spec(const Context& c, const Plan& plan, const YAML::Node& key_node) {
  const std::string name = scalar_text(c, key_node, "setting", "a setting name");
  const SettingSpec* spec = plan.experiment->setting(name);
  if (!spec) {
    std::string known;
    for (const auto& s : plan.experiment->settings) known += (known.empty() ? "" : ", ") + s.name;
    std::string hint = name == "seed" ? " (seeds go in `seeds:`)" : name == "rig" ? " (rigs go in `rigs:`)" : "";
    c.fail(key_node, name, "unknown setting of experiment '" + plan.experiment->name + "'" + hint + "; known: " + known);
  }
  return *spec;
}

Settings parse_settings_map(const Context& c, const Plan& plan, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) c.fail(node, key, "expected a map of setting: value");
  Settings out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const SettingSpec& spec = setting_spec(c, plan, it->first);
    out[spec.name] = parse_value(c, it->second, spec.name, spec.type);
  }
  return out;
}

std::uint64_t parse_seed(const Context& c, const YAML::Node& node, const std::string& key) {
  const std::string text = scalar_text(c, node, key, "a non-negative integer");
  std::uint64_t s = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), s);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) c.fail(node, key, "expected a non-negative integer, got '" + text + "'");
  return s;
}

int parse_positive(const Context& c, const YAML::Node& node, const std::string& key) {
  const std::string text = scalar_text(c, node, key, "a positive integer");
  int i = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), i);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || i < 1) c.fail(node, key, "expected a positive integer, got '" + text + "'");
  return i;
}

void parse_seeds(const Context& c, Plan& plan, const YAML::Node& node) {
  if (node.IsSequence()) {
    if (node.size() == 0) c.fail(node, "seeds", "empty list: a sweep needs at least one seed");
    if (node.size() > static_cast<std::size_t>(kMaxSeeds))
      c.fail(node, "seeds", "at most " + std::to_string(kMaxSeeds) + " seeds, got " + std::to_string(node.size()));
    for (const auto& s : node) plan.seeds.push_back(parse_seed(c, s, "seeds"));
  } else if (node.IsMap()) {
    std::uint64_t from = 0;
    int count = 0;
    bool has_from = false, has_count = false;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string k = scalar_text(c, it->first, "seeds", "a key");
      if (k == "from") from = parse_seed(c, it->second, "seeds.from"), has_from = true;
      else if (k == "count") count = parse_positive(c, it->second, "seeds.count"), has_count = true;
      else c.fail(it->first, "seeds." + k, "unknown key; seeds take `from` and `count`");
    }
    if (!has_from || !has_count) c.fail(node, "seeds", "needs both `from` and `count`");
    if (count > kMaxSeeds) c.fail(node, "seeds.count", "at most " + std::to_string(kMaxSeeds) + " seeds, got " + std::to_string(count));
    if (from > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(count - 1))
      c.fail(node, "seeds.from", "seeds from " + std::to_string(from) + " on would pass the largest seed, 2^64 - 1");
    for (int i = 0; i < count; ++i) plan.seeds.push_back(from + i);
  } else {
    c.fail(node, "seeds", "expected a list of seeds or {from: S, count: N}");
  }
  std::set<std::uint64_t> seen;
  for (auto s : plan.seeds)
    if (!seen.insert(s).second) c.fail(node, "seeds", "seed " + std::to_string(s) + " appears twice");
}

void parse_slurm(const Context& c, Plan& plan, const YAML::Node& node) {
  if (!node.IsMap()) c.fail(node, "slurm", "expected a map (partition, time, memory, cpus, points_per_task)");
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string k = scalar_text(c, it->first, "slurm", "a key");
    const std::string key = "slurm." + k;
    if (k == "partition") plan.slurm.partition = scalar_text(c, it->second, key, "a partition name");
    else if (k == "time") plan.slurm.time = scalar_text(c, it->second, key, "a time limit such as 00:30:00");
    else if (k == "memory") plan.slurm.memory = scalar_text(c, it->second, key, "a memory size such as 2G");
    else if (k == "cpus") plan.slurm.cpus = parse_positive(c, it->second, key);
    else if (k == "points_per_task") plan.slurm.points_per_task = parse_positive(c, it->second, key);
    else c.fail(it->first, key, "unknown key; slurm takes partition, time, memory, cpus, points_per_task");
  }
}

}  // namespace

PlanError::PlanError(const std::string& file, int line, const std::string& key, const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + key + ": " + problem), line_(line), key_(key) {}

Plan parse_plan(const std::string& text, const std::string& label, const fs::path& base_dir, const std::string& default_rig) {
  const Context c{label, base_dir};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw PlanError(label, e.mark.line + 1, "yaml", "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw PlanError(label, line_of(root), "plan", "expected a map with at least `experiment` and `seeds`");
  try {
    rig::check_unique_keys(root, label);  // yaml-cpp would read the first of a key given twice
  } catch (const rig::ConfigError& e) {
    const std::string what = e.what();
    throw PlanError(label, e.line(), e.key(), what.substr(what.find("given twice")));
  }
  Plan plan;
  plan.file = label;
  const YAML::Node experiment = root["experiment"];
  if (!experiment) throw PlanError(label, 1, "experiment", "missing; one of: " + experiment_names());
  const std::string name = scalar_text(c, experiment, "experiment", "an experiment name");
  plan.experiment = find_experiment(name);
  if (!plan.experiment) c.fail(experiment, "experiment", "unknown experiment '" + name + "'; one of: " + experiment_names());

  std::set<std::string> swept;  // settings in the grid or the list: none may be fixed too
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = scalar_text(c, it->first, "plan", "a key");
    // A copy: yaml-cpp's iterator hands out a temporary pair, so a reference to its
    // second would dangle before the value is read.
    const YAML::Node value = it->second;
    if (key == "experiment") continue;
    if (key == "settings") {
      plan.fixed = parse_settings_map(c, plan, value, "settings");
    } else if (key == "grid") {
      if (!value.IsMap() || value.size() == 0) c.fail(value, "grid", "empty grid: expected a map of setting: [values]");
      for (auto g = value.begin(); g != value.end(); ++g) {
        const SettingSpec& spec = setting_spec(c, plan, g->first);
        const YAML::Node swept_values = g->second;  // a copy, as above
        if (!swept_values.IsSequence()) c.fail(swept_values, spec.name, "expected a list of values to sweep");
        if (swept_values.size() == 0) c.fail(swept_values, spec.name, "empty grid: no values to sweep");
        std::vector<Value> values;
        for (const auto& v : swept_values) {
          Value parsed = parse_value(c, v, spec.name, spec.type);
          for (const auto& seen : values)
            if (seen == parsed) c.fail(v, spec.name, "value '" + parsed.text + "' appears twice");
          values.push_back(parsed);
        }
        plan.grid.emplace_back(spec.name, std::move(values));
        swept.insert(spec.name);
      }
    } else if (key == "list") {
      plan.list_line = line_of(it->first);
      if (!value.IsSequence() || value.size() == 0) c.fail(value, "list", "empty list: expected a list of setting maps");
      for (const auto& entry : value) {
        plan.list.push_back(parse_settings_map(c, plan, entry, "list"));
        for (const auto& [k, v] : plan.list.back()) swept.insert(k);
      }
    } else if (key == "seeds") {
      parse_seeds(c, plan, value);
    } else if (key == "rigs") {
      if (!value.IsSequence() || value.size() == 0) c.fail(value, "rigs", "expected a non-empty list of rig descriptions");
      for (const auto& r : value) plan.rigs.push_back(parse_value(c, r, "rigs", SettingType::path).text);
    } else if (key == "slurm") {
      parse_slurm(c, plan, value);
    } else {
      c.fail(it->first, key, "unknown key; a plan takes experiment, settings, grid, list, seeds, rigs, slurm");
    }
  }
  if (plan.seeds.empty()) throw PlanError(label, line_of(root), "seeds", "missing: every point needs a seed (e.g. seeds: [1, 2, 3])");
  for (const auto& [k, v] : plan.fixed)
    if (swept.count(k)) c.fail(root["settings"], k, "both fixed in `settings` and swept in `grid` or `list`");
  for (const auto& [name, values] : plan.grid)
    for (const auto& entry : plan.list)
      if (entry.count(name)) c.fail(root["list"], name, "both in `grid` and in `list`");
  if (plan.list.empty()) plan.list.emplace_back();
  if (plan.rigs.empty()) plan.rigs.push_back(fs::weakly_canonical(default_rig).string());
  for (const auto& required : plan.experiment->required) {
    const bool everywhere = plan.fixed.count(required) ||
                            std::any_of(plan.grid.begin(), plan.grid.end(), [&](const auto& g) { return g.first == required; });
    bool in_every_entry = true;
    for (const auto& entry : plan.list) in_every_entry = in_every_entry && entry.count(required);
    if (!everywhere && !in_every_entry)
      c.fail(root, required, "required by experiment '" + plan.experiment->name + "' and missing from some points");
  }
  // Counted before anything is expanded: a 1000-value grid times 100,000 seeds would fill
  // memory long before the first point runs.
  std::uint64_t points = plan.list.size() * plan.seeds.size() * plan.rigs.size();
  for (const auto& [name, values] : plan.grid) {
    points = points > kMaxPoints ? points : points * values.size();
  }
  if (points > kMaxPoints)
    c.fail(root["grid"] ? root["grid"] : root, "grid", "the plan has more than " + std::to_string(kMaxPoints) +
                                                           " points (grid values x list entries x seeds x rigs)");
  return plan;
}

Plan read_plan(const fs::path& file, const std::string& default_rig) {
  std::string text;
  try {
    text = model::read_input_file(file, model::InputKind::kRigDescription);  // a plan is as small as a rig file
  } catch (const model::InputError& e) {
    throw PlanError(file.string(), 0, "plan", e.problem());
  }
  return parse_plan(text, file.string(), fs::absolute(file).parent_path(), default_rig);
}

}  // namespace eyehand::sweep
