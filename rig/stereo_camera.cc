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
  // A frame of another size would be read past its end by every consumer that trusts
  // the spec (detectors, the recorder, the learner's pixel coordinates).
  for (const auto& [image, eye] : {std::pair{&frame.left, "left"}, std::pair{&frame.right, "right"}}) {
    if (image->cols != spec_.width || image->rows != spec_.height || image->type() != CV_8UC3) {
      return {StatusCode::kDeviceError, "stereo camera '" + name() + "': the backend delivered a " + eye + " image of " +
                                            std::to_string(image->cols) + " x " + std::to_string(image->rows) + " px with " +
                                            std::to_string(image->channels()) + " channel(s) of " +
                                            std::to_string(image->elemSize1() * 8) + " bit, the spec says " +
                                            std::to_string(spec_.width) + " x " + std::to_string(spec_.height) +
                                            " px, 3 channels of 8 bit (BGR)"};
    }
  }
  return s;
}

}  // namespace eyehand::rig
