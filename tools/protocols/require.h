// A protocol's precondition: when `ok` is false, throws std::invalid_argument with `what`,
// which names the protocol, the setting and its value.
#pragma once

#include <stdexcept>
#include <string>

namespace eyehand::protocols {

inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace eyehand::protocols
