// eyehand_rig's side of the OpenCV camera module (camera_module.h).
#include "rig/backends/camera/camera_module.h"

#include "model/core/module_library.h"

namespace eyehand::rig {

namespace {
#ifdef EYEHAND_LINKED_MODULES  // a build with the module's code linked in (the fuzz targets)
constexpr auto kLinkedEntry = &eyehand_opencv_camera_v1;
#else
constexpr const OpencvCameraModuleV1* (*kLinkedEntry)() = nullptr;
#endif
}  // namespace

const OpencvCameraModuleV1& opencv_camera_module() {
  static const OpencvCameraModuleV1& table =
      module_table<OpencvCameraModuleV1>("libeyehand_opencv_camera.so", "eyehand_opencv_camera_v1",
                                         reinterpret_cast<const void*>(&opencv_camera_module), kLinkedEntry);
  return table;
}

}  // namespace eyehand::rig
