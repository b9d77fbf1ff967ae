// A plugin whose descriptor layout is right but which says it was built against
// another OpenCV: what a plugin built on another machine looks like to the loader.
#include "rig/plugin_api.h"

namespace {
EyehandRigBuildFingerprint fingerprint() {
  EyehandRigBuildFingerprint f = EYEHAND_RIG_BUILD_FINGERPRINT;
  f.opencv = "0.0.0-elsewhere";
  return f;
}
const EyehandRigPluginV1 kDescriptor{eyehand::rig::kRigPluginAbiVersion, "wrong_fingerprint", "built elsewhere", nullptr,
                                     fingerprint()};
}  // namespace

extern "C" const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) { return &kDescriptor; }
