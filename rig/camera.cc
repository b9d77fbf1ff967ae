#include "rig/camera.h"

#include <stdexcept>

namespace eyehand::rig {

void validate_pinhole(const char* what, int width, int height, double fx, double fy, double cx, double cy) {
  auto bad = [what](const char* field, double v) {
    throw std::invalid_argument(std::string(what) + ": " + field + " = " + std::to_string(v) + " is not valid");
  };
  if (width <= 0 || width > kMaxImageSide) bad("width", width);
  if (height <= 0 || height > kMaxImageSide) bad("height", height);
  if (!(fx > 0)) bad("fx", fx);
  if (!(fy > 0)) bad("fy", fy);
  if (!(cx >= -0.5 && cx <= width - 0.5)) bad("cx", cx);
  if (!(cy >= -0.5 && cy <= height - 0.5)) bad("cy", cy);
}

void CameraSpec::validate() const { validate_pinhole("camera spec", width, height, fx, fy, cx, cy); }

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
