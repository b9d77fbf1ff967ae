// A plugin built as a plain shared library, without eyehand_rig_plugin(): nothing states
// which yaml-cpp it was compiled against, so the loader cannot trust its YAML::Node.
#include "rig/plugin_api.h"

namespace {
const EyehandRigPluginV1 kDescriptor{eyehand::rig::kRigPluginAbiVersion, "unstated_yaml_cpp", "built by hand", nullptr,
                                     EYEHAND_RIG_BUILD_FINGERPRINT};
}  // namespace

extern "C" const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) { return &kDescriptor; }
