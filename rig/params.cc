#include "rig/params.h"
#include "model/core/number_text.h"

#include "model/input_file.h"

#include <cstdio>
#include <map>

namespace eyehand::rig {

ConfigError::ConfigError(std::string file, int line, std::string key, const std::string& problem)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? std::string() : key + ": ") + problem),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

namespace detail {
std::string describe(const YAML::Node& value) {
  switch (value.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + model::quote_for_message(value.Scalar()) + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "an undefined value";
  }
}
std::string number_text(double v) { return exact_number(v); }
}  // namespace detail

Params::Params(YAML::Node node, std::string file, std::string path, std::filesystem::path base_dir)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), base_dir_(std::move(base_dir)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(file_, line(), path_, "expected a map of keys, got " + detail::describe(node_));
  }
}

int Params::line() const {
  if (!node_ || node_.IsNull()) return 0;
  const YAML::Mark mark = node_.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

bool Params::has(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return false;
  const YAML::Node v = node_[key];
  return v.IsDefined();
}

std::string Params::full_key(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

int Params::line_of(const std::string& key) const {
  if (node_ && node_.IsMap()) {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) {
        const YAML::Mark m = it->first.Mark();
        if (m.line >= 0) return m.line + 1;
      }
    }
  }
  return line();
}

void Params::fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(file_, line_of(key), full_key(key), problem);
}

std::vector<std::string> Params::keys(const std::string& what) const {
  std::vector<std::string> out;
  if (!node_ || !node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      const YAML::Mark m = it->first.Mark();
      throw ConfigError(file_, m.line >= 0 ? m.line + 1 : line(), path_,
                        "a " + what + " name must be a plain string, got " + detail::describe(it->first));
    }
    out.push_back(it->first.Scalar());
  }
  return out;
}

void Params::accept(const std::string& key) const { used_->insert(key); }

std::filesystem::path Params::get_path(const std::string& key, const std::filesystem::path& fallback) const {
  if (!has(key)) {
    used_->insert(key);
    return fallback;
  }
  std::filesystem::path p = require<std::string>(key);
  if (p.empty()) fail(key, "expected a path, got an empty string");
  return (p.is_relative() ? base_dir_ / p : p).lexically_normal();
}

std::filesystem::path Params::require_path(const std::string& key) const {
  std::filesystem::path p = require<std::string>(key);
  if (p.empty()) fail(key, "expected a path, got an empty string");
  return (p.is_relative() ? base_dir_ / p : p).lexically_normal();
}

Eigen::Vector3d Params::get_vector3(const std::string& key, const Eigen::Vector3d& fallback) const {
  if (!has(key)) {
    used_->insert(key);
    return fallback;
  }
  return require_vector3(key);
}

Eigen::Vector3d Params::require_vector3(const std::string& key) const {
  const auto v = require<std::vector<double>>(key);
  if (v.size() != 3) fail(key, "expected three numbers [x, y, z], got " + std::to_string(v.size()));
  const Eigen::Vector3d out(v[0], v[1], v[2]);
  if (!out.allFinite()) fail(key, "every item must be finite");
  return out;
}

Params Params::section(const std::string& key) const {
  used_->insert(key);
  if (!has(key)) return Params(YAML::Node(), file_, full_key(key), base_dir_);
  const YAML::Node v = node_[key];
  if (!v.IsMap() && !v.IsNull()) fail(key, "expected a map of keys, got " + detail::describe(v));
  return Params(v, file_, full_key(key), base_dir_);
}

namespace {

// Aliases let a few lines name a tree of billions of nodes, each walk over it as long:
// the walk counts what it visits and stops at the limit.
void check_unique_keys_in(const YAML::Node& node, const std::string& file, const std::string& path, long& budget) {
  if (--budget < 0) {
    throw ConfigError(file, node.Mark().line + 1, path,
                      "the document holds more than " + std::to_string(kMaxYamlNodes) +
                          " values (counting each use of an alias): too large for a configuration");
  }
  if (node.IsMap()) {
    std::map<std::string, int> lines;  // key -> 1-based line of its first use
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
      const int line = it->first.Mark().line + 1;
      const std::string full = path.empty() ? key : path + "." + key;
      const auto [first, inserted] = lines.emplace(key, line);
      if (!inserted) throw ConfigError(file, line, full, "given twice (first on line " + std::to_string(first->second) + ")");
      check_unique_keys_in(it->second, file, full, budget);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) check_unique_keys_in(node[i], file, path + "[" + std::to_string(i) + "]", budget);
  }
}

}  // namespace

void check_unique_keys(const YAML::Node& doc, const std::string& file) {
  long budget = kMaxYamlNodes;
  check_unique_keys_in(doc, file, "", budget);
}

void Params::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    if (used_->count(key)) continue;
    std::string known;
    for (const auto& k : *used_) known += (known.empty() ? "" : ", ") + k;
    const YAML::Mark m = it->first.Mark();
    throw ConfigError(file_, m.line >= 0 ? m.line + 1 : line(), full_key(key),
                      "unknown key" + (known.empty() ? std::string() : " (known here: " + known + ")"));
  }
}

}  // namespace eyehand::rig
