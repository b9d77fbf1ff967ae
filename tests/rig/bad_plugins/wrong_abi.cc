// A plugin built for another ABI version.
#include "rig/plugin_api.h"

namespace {
const EyehandRigPluginV1 kDescriptor{eyehand::rig::kRigPluginAbiVersion + 998, "wrong_abi", "built for ABI 999", nullptr};
}

extern "C" const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) { return &kDescriptor; }
