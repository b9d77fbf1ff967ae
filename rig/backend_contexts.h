// What a rig hands a backend and each component it asks for, built from the rig
// description. One place, so whoever creates backends from a rig file (Rig::configure, the
// rig-file fuzz target) gives them exactly what a running rig gives them.
#pragma once

#include "rig/backend.h"
#include "rig/rig_config.h"

#include <string>

namespace eyehand::rig {

// The backend's shared section (`backends: NAME:`, empty when absent), the rig file, the
// model, the tick, and a seed derived from the rig's seed and the backend's name.
BackendContext make_backend_context(const RigConfig& rig, const std::string& backend);

// The component's section with the keys the rig itself reads already accepted ("backend",
// "kind", and a joint group's "max_velocity"), and a seed derived from its name.
ComponentContext make_component_context(const RigConfig& rig, const ComponentConfig& component);

}  // namespace eyehand::rig
