// Checks a configuration struct's numeric fields. A broken rule throws std::invalid_argument
// naming the struct, the field and the value: "FixationConfig.gain = 3: must be in (0, 2]".
// Header-only and free of dependencies, so that every library's validate() uses the same
// message form (model/core is floor 0 of the include graph).
//
//   void FixationConfig::validate() const {
//     const FieldCheck require("FixationConfig");
//     require(gain > 0.0 && gain <= 2.0, "gain", gain, "must be in (0, 2]");
#pragma once

#include "model/core/number_text.h"

#include <stdexcept>
#include <string>
#include <string_view>

namespace eyehand {

class FieldCheck {
 public:
  // `owner` prefixes every field name ("" when the field names carry their own prefix).
  explicit FieldCheck(std::string owner) : owner_(std::move(owner)) {}

  void operator()(bool ok, std::string_view field, double value, std::string_view rule) const {
    if (!ok) fail(field, value, rule);
  }
  // The rule broken, unconditionally (for checks that decide by themselves).
  [[noreturn]] void fail(std::string_view field, double value, std::string_view rule) const {
    // The value as to_chars writes it: the same text whatever locale a host program set.
    std::string m = owner_.empty() ? std::string() : owner_ + '.';
    m.append(field).append(" = ").append(exact_number(value)).append(": ").append(rule);
    throw std::invalid_argument(m);
  }

 private:
  std::string owner_;
};

}  // namespace eyehand
