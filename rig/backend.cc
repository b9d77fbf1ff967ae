#include "rig/backend.h"

namespace eyehand::rig {

const char* component_kind_name(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::kJointGroup: return "joint_group";
    case ComponentKind::kStereoCamera: return "stereo_camera";
    case ComponentKind::kCamera: return "camera";
  }
  return "unknown";
}

std::unique_ptr<JointGroup> Backend::make_joint_group(const ComponentContext& ctx) {
  ctx.params.fail("backend", "this backend offers no joint groups");
}

std::unique_ptr<StereoCamera> Backend::make_stereo_camera(const ComponentContext& ctx) {
  ctx.params.fail("backend", "this backend offers no stereo cameras");
}

std::unique_ptr<Camera> Backend::make_camera(const ComponentContext& ctx) {
  ctx.params.fail("backend", "this backend offers no (mono) cameras");
}

}  // namespace eyehand::rig
