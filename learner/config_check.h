// The checks every learner config makes of its fields, in one place: a failure throws
// std::invalid_argument "ElmConfig.hidden_neurons = 0: must be >= 1", naming the struct,
// the field, the value and the rule in FieldCheck's form (model/core/field_check.h), the
// one every library's validate() gives.
#pragma once

#include "model/core/field_check.h"
#include "model/core/number_text.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace eyehand::learner {

class ConfigCheck {
 public:
  explicit ConfigCheck(std::string config) : config_(config), field_check_(std::move(config)) {}

  [[noreturn]] void fail(const std::string& field, double value, const std::string& rule) const {
    field_check_.fail(field, value, rule);
  }
  void at_least(const std::string& field, long long value, long long min) const {
    if (value < min) fail(field, static_cast<double>(value), "must be >= " + std::to_string(min));
  }
  void positive(const std::string& field, double value) const {
    if (!(value > 0 && std::isfinite(value))) fail(field, value, "must be > 0");
  }
  void non_negative(const std::string& field, double value) const {
    if (!(value >= 0 && std::isfinite(value))) fail(field, value, "must be finite and >= 0");
  }
  // (0, 1]: a density or a probability that may not be zero.
  void fraction(const std::string& field, double value) const {
    if (!(value > 0 && value <= 1)) fail(field, value, "must be in (0, 1]");
  }
  // The input range the learner scales its inputs from: finite, lo below hi.
  void input_range(double lo, double hi) const {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) {
      fail("input_lo", lo, "must be below input_hi (" + exact_number(hi) + ")");
    }
  }
  // A nested config's own validate(), its message prefixed with this field.
  template <typename Nested>
  void nested(const std::string& field, const Nested& config) const {
    try {
      config.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(config_ + "." + field + ": " + e.what());
    }
  }

 private:
  std::string config_;
  FieldCheck field_check_;
};

}  // namespace eyehand::learner
