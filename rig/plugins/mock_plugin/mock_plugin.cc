// The mock backend packaged as a plugin. Everything a plugin needs is here: the
// descriptor (with the build fingerprint) and the entry point, the one symbol the
// library exports (eyehand_rig_plugin() in CMake); the backend itself is ordinary C++
// against the rig headers.
#include "rig/backends/mock/mock_backend.h"
#include "rig/plugin_api.h"

namespace {

eyehand::rig::Backend* create(const eyehand::rig::BackendContext& context) {
  return eyehand::rig::make_mock_backend(context).release();
}

const EyehandRigPluginV1 kDescriptor{
    eyehand::rig::kRigPluginAbiVersion,
    "loaded_mock",
    "the mock backend, loaded as a plugin (first-order joints, synthetic stereo, faults)",
    &create,
    EYEHAND_RIG_BUILD_FINGERPRINT,
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) {
  return &kDescriptor;
}
