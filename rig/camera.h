// A single colour camera: one image per frame with its stamp (a wrist camera, a scene
// camera beside the robot, one USB webcam). The stereo pair the experiments need is
// rig/stereo_camera.h; a rig may have any number of these beside it.
#pragma once

#include "model/core/pinhole.h"
#include "rig/lifecycle.h"
#include "rig/stamp.h"
#include "rig/status.h"

#include <opencv2/core.hpp>

#include <string>

namespace eyehand::rig {

// "" when `image` is 8-bit BGR of width x height, else what a camera read says of it:
// "<what>: the backend delivered <an eye's / an> image of W x H px with C channel(s) of B
// bit, the spec says ...". A frame of another size would be read past its end by every
// consumer that trusts the spec (detectors, the recorder, the learner's pixel coordinates).
std::string check_camera_image(const cv::Mat& image, int width, int height, const std::string& what,
                               const std::string& which = "an");

// A camera's intrinsics: the one pinhole type (model/core/pinhole.h).
using CameraSpec = PinholeIntrinsics;

struct CameraFrame {
  cv::Mat image;      // CV_8UC3, BGR, height x width
  SampleStamp stamp;  // the exposure's instant
};

class Camera : public Component {
 public:
  using Component::Component;

  // Valid from configure until cleanup.
  const CameraSpec& spec() const { return spec_; }

  // As StereoCamera::read: the newest frame; kNoData (frame untouched), kStale (the
  // same sequence number again) or kDeviceError, and an image that is not 8-bit BGR of
  // the spec's size is kDeviceError naming the camera and both sizes.
  Status read(CameraFrame& frame);

 protected:
  void set_spec(const CameraSpec& spec) {
    spec.validate();
    spec_ = spec;
  }
  virtual Status do_read(CameraFrame& frame) = 0;

 private:
  CameraSpec spec_;
};

}  // namespace eyehand::rig
