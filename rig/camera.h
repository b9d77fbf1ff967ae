// A single colour camera: one image per frame with its stamp (a wrist camera, a scene
// camera beside the robot, one USB webcam). The stereo pair the experiments need is
// rig/stereo_camera.h; a rig may have any number of these beside it.
#pragma once

#include "rig/lifecycle.h"
#include "rig/stamp.h"
#include "rig/status.h"

#include <opencv2/core.hpp>

#include <string>

namespace eyehand::rig {

// Largest image side accepted anywhere (px): 16384 keeps a stereo pair's 2 * width
// and width * height * 4 bytes far inside int.
inline constexpr int kMaxImageSide = 16384;

// Throws std::invalid_argument "<what>: <field> = <value> is not valid" for intrinsics no
// camera has: a side of 0 or above kMaxImageSide, a focal length that is not positive,
// a principal point outside the image.
void validate_pinhole(const char* what, int width, int height, double fx, double fy, double cx, double cy);

// "" when `image` is 8-bit BGR of width x height, else what a camera read says of it:
// "<what>: the backend delivered <an eye's / an> image of W x H px with C channel(s) of B
// bit, the spec says ...". A frame of another size would be read past its end by every
// consumer that trusts the spec (detectors, the recorder, the learner's pixel coordinates).
std::string check_camera_image(const cv::Mat& image, int width, int height, const std::string& what,
                               const std::string& which = "an");

// Pinhole intrinsics (px; (0,0) is the centre of the top-left pixel).
struct CameraSpec {
  int width = 640;
  int height = 480;
  double fx = 686.2;
  double fy = 686.2;
  double cx = 319.5;
  double cy = 239.5;
  // Throws std::invalid_argument naming the field and value.
  void validate() const;
};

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
