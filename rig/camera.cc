#include "rig/camera.h"

#include <stdexcept>

namespace eyehand::rig {

std::string check_camera_image(const cv::Mat& image, int width, int height, const std::string& what,
                               const std::string& which) {
  if (image.cols == width && image.rows == height && image.type() == CV_8UC3) return "";
  return what + ": the backend delivered " + which + " image of " + std::to_string(image.cols) + " x " +
         std::to_string(image.rows) + " px with " + std::to_string(image.channels()) + " channel(s) of " +
         std::to_string(image.elemSize1() * 8) + " bit, the spec says " + std::to_string(width) + " x " +
         std::to_string(height) + " px, 3 channels of 8 bit (BGR)";
}

Status Camera::read(CameraFrame& frame) {
  if (!unreachable().empty()) return {StatusCode::kDeviceError, unreachable()};
  if (lifecycle_state() == LifecycleState::kUnconfigured) {
    return {StatusCode::kNotActive, "camera '" + name() + "' is not configured"};
  }
  const Status s = do_read(frame);
  if (!s && s.code() != StatusCode::kStale) return s;
  if (const std::string bad = check_stamp(frame.stamp, "camera '" + name() + "'"); !bad.empty()) {
    return {StatusCode::kDeviceError, bad};
  }
  if (std::string bad = check_camera_image(frame.image, spec_.width, spec_.height, "camera '" + name() + "'"); !bad.empty()) {
    return {StatusCode::kDeviceError, bad};
  }
  return s;
}

}  // namespace eyehand::rig
