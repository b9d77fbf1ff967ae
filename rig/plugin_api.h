// The entry point an out-of-tree backend plugin exports (see README.md, "Writing a rig backend plugin").
//
// A plugin is a shared library named libeyehand_<anything>.so that defines
//
//   extern "C" const EyehandRigPluginV1* eyehand_rig_plugin_v1(void);
//
// returning a pointer to a static descriptor. The loader checks abi_version
// against kRigPluginAbiVersion and refuses a mismatch with a message naming the file.
// The plugin is built against the same eyehand rig headers and the same C++
// standard library as the program that loads it: the descriptor hands C++ objects
// across, and abi_version is bumped whenever a rig interface header changes.
#pragma once

#include "rig/backend.h"

#include <cstdint>

namespace eyehand::rig {
// Bump on any change to backend.h, joint_group.h, stereo_camera.h, lifecycle.h,
// params.h, status.h, stamp.h, sim_clock.h, target_placer.h, ground_truth.h.
inline constexpr std::uint32_t kRigPluginAbiVersion = 3;  // 3: step limits, emergency stop, image checks
}  // namespace eyehand::rig

extern "C" {

struct EyehandRigPluginV1 {
  std::uint32_t abi_version;  // kRigPluginAbiVersion the plugin was built with
  const char* name;           // the backend name rig files use: "backend: <name>"
  const char* description;    // one line for `eyehand backends`
  // Creates the backend for one rig. Ownership passes to the caller, who deletes it
  // (virtual destructor) before unloading the library. Throws ConfigError for bad
  // parameters, std::runtime_error when the device cannot be opened.
  eyehand::rig::Backend* (*create)(const eyehand::rig::BackendContext& context);
};

// The symbol the loader looks up.
#define EYEHAND_RIG_PLUGIN_ENTRY_POINT "eyehand_rig_plugin_v1"
typedef const EyehandRigPluginV1* (*EyehandRigPluginEntryV1)(void);

}  // extern "C"
