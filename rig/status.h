// Status: the value every in-loop call of the rig returns. Device faults, dropped
// frames and the end of a recording are statuses, never exceptions, so that a
// control loop can decide what to do with them.
#pragma once

#include <ostream>
#include <string>
#include <utility>

namespace eyehand::rig {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // a command was rejected (wrong size, NaN/Inf, unknown mode); nothing applied
  kNotActive,        // the component is not in the active lifecycle state
  kNoData,           // no sample available this tick (a dropped frame, not yet measured)
  kStale,            // a sample is older than the observation it belongs to, or repeats
  kDeviceError,      // the device reported a fault or stopped answering
  kEndOfStream,      // a recording has no more ticks
  kUnsupported,      // the backend does not offer this operation
  kEmergencyStop,    // stopped: joints hold their measured position, commands are refused
};

// Stable lower-case name of a code ("ok", "invalid_argument", ...), used in files.
const char* status_code_name(StatusCode code);
// Inverse of status_code_name; throws std::invalid_argument naming the text.
StatusCode status_code_from_name(const std::string& name);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status ok() { return {}; }

  bool is_ok() const { return code_ == StatusCode::kOk; }
  explicit operator bool() const { return is_ok(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "<code name>: <message>", or "ok".
  std::string to_string() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline std::ostream& operator<<(std::ostream& os, const Status& s) { return os << s.to_string(); }

}  // namespace eyehand::rig
