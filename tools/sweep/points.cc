#include "tools/sweep/points.h"

#include "model/input_file.h"
#include "model/core/atomic_file.h"
#include "rig/seed.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <type_traits>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;

// Every string that defines what a point computes, one per line; the id hashes it.
std::string canonical(const std::string& experiment, const Point& p) {
  std::string s = "experiment=" + experiment + "\n";
  for (const auto& [k, v] : p.settings) s += k + "=" + v.text + "\n";
  s += "seed=" + std::to_string(p.seed) + "\nrig=" + p.rig + "\n";
  return s;
}

std::string point_id(const std::string& experiment, const Point& p) {
  const std::string c = canonical(experiment, p);
  char buf[24];
  std::snprintf(buf, sizeof buf, "p%016" PRIx64, rig::fnv1a64(c.data(), c.size(), rig::kSeedHashBasis));
  return buf;
}

const char* type_key(SettingType t) {
  switch (t) {
    case SettingType::boolean: return "boolean";
    case SettingType::integer: return "integer";
    case SettingType::real: return "real";
    case SettingType::path: return "path";
  }
  return "?";
}

SettingType type_from_key(const std::string& k, const fs::path& file) {
  for (auto t : {SettingType::boolean, SettingType::integer, SettingType::real, SettingType::path})
    if (k == type_key(t)) return t;
  throw std::runtime_error(file.string() + ": unknown setting type '" + k + "'");
}

}  // namespace

std::vector<Point> expand(const Plan& plan) {
  // Grid combinations, first grid setting slowest.
  std::vector<Settings> combos{plan.fixed};
  for (const auto& [name, values] : plan.grid) {
    std::vector<Settings> next;
    for (const auto& c : combos)
      for (const auto& v : values) {
        Settings s = c;
        s[name] = v;
        next.push_back(std::move(s));
      }
    combos = std::move(next);
  }
  std::vector<Point> points;
  std::set<std::string> ids;
  for (const auto& rig : plan.rigs)
    for (const auto& combo : combos)
      for (const auto& entry : plan.list)
        for (const auto seed : plan.seeds) {
          Point p;
          p.settings = combo;
          for (const auto& [k, v] : entry) p.settings[k] = v;
          p.seed = seed;
          p.rig = rig;
          p.id = point_id(plan.experiment->name, p);
          if (!ids.insert(p.id).second)
            throw PlanError(plan.file, plan.list_line, "list", "two entries describe the same point (" + canonical(plan.experiment->name, p) + ")");
          points.push_back(std::move(p));
        }
  return points;
}

std::vector<std::string> point_arguments(const ExperimentSpec& experiment, const Point& point, const fs::path& out) {
  std::vector<std::string> args = experiment.command;
  args.insert(args.end(), {"--out", out.string(), "--rig", point.rig, "--seed", std::to_string(point.seed)});
  for (const auto& [name, value] : point.settings) {
    const SettingSpec* spec = experiment.setting(name);
    if (!spec) throw std::invalid_argument("setting '" + name + "' is not one of experiment '" + experiment.name + "'");
    if (spec->type == SettingType::boolean) {
      if (value.text == "true") args.push_back(spec->flag);
    } else {
      args.insert(args.end(), {spec->flag, value.text});
    }
  }
  return args;
}

std::vector<std::string> swept_settings(const std::vector<Point>& points) {
  std::vector<std::string> names;
  std::map<std::string, std::set<std::string>> values;
  for (const auto& p : points)
    for (const auto& [k, v] : p.settings) {
      if (!values.count(k)) names.push_back(k);
      values[k].insert(v.text);
    }
  // A setting varies when it takes several values or is missing from some points (a list
  // entry without it).
  std::vector<std::string> swept;
  for (const auto& n : names)
    if (values[n].size() > 1 || std::any_of(points.begin(), points.end(), [&](const Point& p) { return !p.settings.count(n); }))
      swept.push_back(n);
  std::set<std::string> rigs;
  for (const auto& p : points) rigs.insert(p.rig);
  if (rigs.size() > 1) swept.push_back("rig");
  return swept;
}

void write_manifest(const fs::path& dir, const SweepManifest& m) {
  nlohmann::ordered_json j;
  j["format"] = "eyehand-sweep v1";
  j["experiment"] = m.experiment;
  j["plan"] = m.plan_file;
  j["slurm"] = {{"partition", m.slurm.partition}, {"time", m.slurm.time}, {"memory", m.slurm.memory},
                {"cpus", m.slurm.cpus}, {"points_per_task", m.slurm.points_per_task}};
  j["points"] = nlohmann::ordered_json::array();
  for (const auto& p : m.points) {
    nlohmann::ordered_json settings = nlohmann::ordered_json::object();
    for (const auto& [k, v] : p.settings) settings[k] = {{"type", type_key(v.type)}, {"value", v.text}};
    j["points"].push_back({{"id", p.id}, {"seed", p.seed}, {"rig", p.rig}, {"settings", settings}});
  }
  eyehand::write_file_atomic(dir / "sweep.json", j.dump(2) + "\n");
}

SweepManifest read_manifest(const fs::path& dir) {
  const fs::path file = dir / "sweep.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) throw std::runtime_error(file.string() + ": cannot open (not a sweep folder, or the sweep never started)");
  return parse_manifest(model::read_input_file(file, model::InputKind::kManifest), file.string());
}

namespace {

// An integer field read as `T` only when it is an integer in T's range: nlohmann's get
// would convert 1e300 into an int by a cast that C++ leaves undefined.
template <typename T>
T integer_field(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  bool fits = false;
  if (v.is_number_unsigned()) {
    fits = v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max());
  } else if (v.is_number_integer()) {
    const std::int64_t i = v.get<std::int64_t>();
    if constexpr (std::is_signed_v<T>) fits = i >= std::numeric_limits<T>::min() && i <= std::numeric_limits<T>::max();
    else fits = i >= 0;
  }
  if (!fits) throw std::runtime_error(std::string(key) + " = " + model::quote_for_message(v.dump()) + " is not an integer in range");
  return v.get<T>();
}

}  // namespace

SweepManifest parse_manifest(const std::string& text, const std::string& label) {
  SweepManifest m;
  try {
    const auto j = nlohmann::json::parse(text);
    if (j.at("format") != "eyehand-sweep v1") throw std::runtime_error("format is not 'eyehand-sweep v1'");
    m.experiment = j.at("experiment").get<std::string>();
    if (!find_experiment(m.experiment)) throw std::runtime_error("unknown experiment '" + m.experiment + "'");
    m.plan_file = j.at("plan").get<std::string>();
    const auto& s = j.at("slurm");
    m.slurm = {s.at("partition"), s.at("time"), s.at("memory"), integer_field<int>(s, "cpus"), integer_field<int>(s, "points_per_task")};
    for (const auto& jp : j.at("points")) {
      Point p;
      p.id = jp.at("id").get<std::string>();
      p.seed = integer_field<std::uint64_t>(jp, "seed");
      p.rig = jp.at("rig").get<std::string>();
      for (const auto& [k, v] : jp.at("settings").items())
        p.settings[k] = Value{type_from_key(v.at("type").get<std::string>(), label), v.at("value").get<std::string>()};
      m.points.push_back(std::move(p));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(label + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(label + ": " + e.what());
  }
  return m;
}

}  // namespace eyehand::sweep
