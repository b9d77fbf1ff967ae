// The replay backend: plays a recording (rig/recording.h) back as a rig. Each
// component replays the recorded component of the same name (or the one named by
// its "source:" key): the same frames, states, stamps, sequence numbers and
// statuses at the same ticks. Commands are checked and accepted (last_command())
// but change nothing. Stepping past the last recorded tick returns kEndOfStream.
//
//   backends:
//     replay: {recording: path/to/recording}   # relative to the rig file
#pragma once

#include "rig/backend.h"

#include <memory>

namespace eyehand::rig {

// Throws ConfigError for a bad section, std::runtime_error for a recording that
// cannot be read or is incomplete.
std::unique_ptr<Backend> make_replay_backend(const BackendContext& context);

}  // namespace eyehand::rig
