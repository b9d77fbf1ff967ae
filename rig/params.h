// Reading rig YAML with errors that say where: every failure names the file, the
// line and the key ("assets/rigs/sim.yaml:12: components.arm.time_constant: expected
// a number, got 'fast'"). Each section is read through a Params, which also catches
// keys nobody asked for (finish()).
#pragma once

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::rig {

// A bad rig description. what() is "FILE:LINE: KEY: problem".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based, 0 when unknown
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

class Params {
 public:
  // An empty section (every get() returns its fallback).
  Params() = default;
  // `node` is a map or null; `file` names the source in messages; `path` is the
  // dotted key of this section ("components.arm"); `base_dir` resolves relative paths.
  Params(YAML::Node node, std::string file, std::string path, std::filesystem::path base_dir);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const std::filesystem::path& base_dir() const { return base_dir_; }
  int line() const;  // 1-based line of this section, 0 when unknown
  const YAML::Node& node() const { return node_; }

  bool has(const std::string& key) const;
  // The value of `key` converted to T, or `fallback` when absent. Throws ConfigError
  // for a value of the wrong type. T: bool, int, std::int64_t, std::uint64_t, double,
  // std::string, std::vector of those.
  template <typename T>
  T get(const std::string& key, const T& fallback) const;
  // The same, and throws ConfigError when the key is absent.
  template <typename T>
  T require(const std::string& key) const;
  // get() with the value checked to lie in [lo, hi]; the message states the range and
  // `unit` ("s", "px"). Every duration and size read from a file goes through this, so
  // nothing out of range reaches a conversion that cannot hold it.
  template <typename T>
  T get_in(const std::string& key, const T& fallback, const T& lo, const T& hi, const std::string& unit = "") const;
  // The keys of this section in file order; throws ConfigError naming the line of a
  // key that is not a plain string (`what` says what the keys name: "component").
  std::vector<std::string> keys(const std::string& what) const;
  // A path, resolved against base_dir when relative.
  std::filesystem::path get_path(const std::string& key, const std::filesystem::path& fallback) const;
  std::filesystem::path require_path(const std::string& key) const;
  // Three finite numbers [x, y, z] (a position, an rpy, a point); `fallback` when absent.
  Eigen::Vector3d get_vector3(const std::string& key, const Eigen::Vector3d& fallback) const;
  Eigen::Vector3d require_vector3(const std::string& key) const;
  // A nested section (a map; an empty section when absent). Throws ConfigError when
  // the value is not a map.
  Params section(const std::string& key) const;
  // Throws ConfigError naming the first key of this section that no get/require/
  // section call asked for (with the keys that are known here).
  void finish() const;
  // Marks a key as read without reading it.
  void accept(const std::string& key) const;
  // Throws ConfigError at `key` (or at the section when the key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  std::string full_key(const std::string& key) const;
  int line_of(const std::string& key) const;
  template <typename T>
  T convert(const std::string& key, const YAML::Node& value) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::filesystem::path base_dir_;
  std::shared_ptr<std::set<std::string>> used_ = std::make_shared<std::set<std::string>>();
};

// Most values a configuration may hold, each use of an alias counted: a YAML alias bomb
// (a few lines that name billions of values) is refused before anything walks it.
inline constexpr long kMaxYamlNodes = 100'000;
// Throws ConfigError naming the key and both lines when a map anywhere in `doc` has a
// key twice (YAML forbids it, and yaml-cpp would silently read the first), and when
// `doc` holds more than kMaxYamlNodes values.
void check_unique_keys(const YAML::Node& doc, const std::string& file);

namespace detail {
template <typename T>
struct TypeName;
template <> struct TypeName<bool> { static constexpr const char* value = "true or false"; };
template <> struct TypeName<int> { static constexpr const char* value = "an integer"; };
template <> struct TypeName<std::int64_t> { static constexpr const char* value = "an integer"; };
template <> struct TypeName<std::uint64_t> { static constexpr const char* value = "a non-negative integer"; };
template <> struct TypeName<double> { static constexpr const char* value = "a number"; };
template <> struct TypeName<std::string> { static constexpr const char* value = "a string"; };
template <typename T>
struct TypeName<std::vector<T>> { static constexpr const char* value = "a list"; };
std::string describe(const YAML::Node& value);
std::string number_text(double v);
}  // namespace detail

template <typename T>
T Params::convert(const std::string& key, const YAML::Node& value) const {
  if constexpr (requires { typename T::value_type; } && !std::is_same_v<T, std::string>) {
    if (!value.IsSequence()) fail(key, std::string("expected a list, got ") + detail::describe(value));
    T out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      using E = typename T::value_type;
      const YAML::Node item = value[i];
      if (!item.IsScalar()) fail(key, "item " + std::to_string(i) + ": expected " + detail::TypeName<E>::value + ", got " + detail::describe(item));
      E v{};
      try {
        v = item.as<E>();
      } catch (const YAML::Exception&) {
        fail(key, "item " + std::to_string(i) + ": expected " + detail::TypeName<E>::value + ", got " + detail::describe(item));
      }
      if constexpr (std::is_floating_point_v<E>) {
        if (!std::isfinite(v)) fail(key, "item " + std::to_string(i) + ": expected a finite number, got " + detail::describe(item));
      }
      out.push_back(v);
    }
    return out;
  } else {
    if (!value.IsScalar()) fail(key, std::string("expected ") + detail::TypeName<T>::value + ", got " + detail::describe(value));
    try {
      const T v = value.as<T>();
      if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(v)) fail(key, "expected a finite number, got " + detail::describe(value));
      }
      return v;
    } catch (const YAML::Exception&) {
      fail(key, std::string("expected ") + detail::TypeName<T>::value + ", got " + detail::describe(value));
    }
  }
}

template <typename T>
T Params::get_in(const std::string& key, const T& fallback, const T& lo, const T& hi, const std::string& unit) const {
  const T v = get<T>(key, fallback);
  if (!(v >= lo && v <= hi)) {
    const std::string u = unit.empty() ? "" : " " + unit;
    fail(key, "must be in [" + detail::number_text(lo) + ", " + detail::number_text(hi) + "]" + u + ", got " +
                  detail::number_text(v) + u);
  }
  return v;
}

template <typename T>
T Params::get(const std::string& key, const T& fallback) const {
  used_->insert(key);
  if (!has(key)) return fallback;
  return convert<T>(key, node_[key]);
}

template <typename T>
T Params::require(const std::string& key) const {
  used_->insert(key);
  if (!has(key)) fail(key, std::string("missing (expected ") + detail::TypeName<T>::value + ")");
  return convert<T>(key, node_[key]);
}

}  // namespace eyehand::rig
