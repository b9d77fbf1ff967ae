// The mock backend: joint groups with first-order dynamics, a synthetic stereo
// camera that draws the hand LED (red) and the target (blue) as discs where a simple
// kinematic model puts them, a simulated clock, a target placer, ground truth, and
// faults injected from the rig description (see rig/backends/mock/mock_faults.h).
#pragma once

#include "rig/backend.h"

#include <memory>

namespace eyehand::rig {

// Throws ConfigError for a bad "backends: mock:" section.
std::unique_ptr<Backend> make_mock_backend(const BackendContext& context);

}  // namespace eyehand::rig
