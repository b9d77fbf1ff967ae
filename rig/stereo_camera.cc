#include "rig/stereo_camera.h"

namespace eyehand::rig {

Status StereoCamera::read(StereoFrame& frame) {
  if (!unreachable().empty()) return {StatusCode::kDeviceError, unreachable()};
  if (lifecycle_state() == LifecycleState::kUnconfigured) {
    return {StatusCode::kNotActive, "stereo camera '" + name() + "' is not configured"};
  }
  const Status s = do_read(frame);
  if (!s && s.code() != StatusCode::kStale) return s;
  if (const std::string bad = check_stamp(frame.stamp, "stereo camera '" + name() + "'"); !bad.empty()) {
    return {StatusCode::kDeviceError, bad};
  }
  for (const auto& [image, eye] : {std::pair{&frame.left, "a left"}, std::pair{&frame.right, "a right"}}) {
    if (std::string bad = check_camera_image(*image, spec_.width, spec_.height, "stereo camera '" + name() + "'", eye);
        !bad.empty()) {
      return {StatusCode::kDeviceError, bad};
    }
  }
  return s;
}

}  // namespace eyehand::rig
