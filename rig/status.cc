#include "rig/status.h"

#include <array>
#include <stdexcept>

namespace eyehand::rig {

namespace {
constexpr std::array<std::pair<StatusCode, const char*>, 9> kNames{{
    {StatusCode::kOk, "ok"},
    {StatusCode::kInvalidArgument, "invalid_argument"},
    {StatusCode::kNotActive, "not_active"},
    {StatusCode::kNoData, "no_data"},
    {StatusCode::kStale, "stale"},
    {StatusCode::kDeviceError, "device_error"},
    {StatusCode::kEndOfStream, "end_of_stream"},
    {StatusCode::kUnsupported, "unsupported"},
    {StatusCode::kEmergencyStop, "emergency_stop"},
}};
}  // namespace

const char* status_code_name(StatusCode code) {
  for (const auto& [c, name] : kNames) {
    if (c == code) return name;
  }
  return "unknown";
}

StatusCode status_code_from_name(const std::string& name) {
  for (const auto& [c, n] : kNames) {
    if (name == n) return c;
  }
  throw std::invalid_argument("unknown status code name '" + name + "'");
}

std::string Status::to_string() const {
  if (is_ok()) return "ok";
  return std::string(status_code_name(code_)) + ": " + message_;
}

}  // namespace eyehand::rig
