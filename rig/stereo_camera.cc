#include "rig/stereo_camera.h"

namespace eyehand::rig {

Status StereoCamera::read(StereoFrame& frame) {
  if (!unreachable().empty()) return {StatusCode::kDeviceError, unreachable()};
  if (lifecycle_state() == LifecycleState::kUnconfigured) {
    return {StatusCode::kNotActive, "stereo camera '" + name() + "' is not configured"};
  }
  frame.left_valid = frame.right_valid = cv::Rect();
  const Status s = do_read(frame);
  requested_left_ = requested_right_ = cv::Rect();  // one read only
  if (!s && s.code() != StatusCode::kStale) return s;
  // A backend that says nothing delivered whole images.
  const cv::Rect whole(0, 0, spec_.width, spec_.height);
  frame.left_valid = frame.left_valid.empty() ? whole : frame.left_valid & whole;
  frame.right_valid = frame.right_valid.empty() ? whole : frame.right_valid & whole;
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
