// A stereo camera: two synchronised colour images with one stamp, like the
// Bumblebee2 (two parallel cameras). YARP calls this a frame grabber.
#pragma once

#include "rig/lifecycle.h"
#include "rig/stamp.h"
#include "rig/status.h"

#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>

namespace eyehand::rig {

// Largest image side accepted anywhere (px): 16384 keeps a stereo pair's 2 * width
// and width * height * 4 bytes far inside int.
inline constexpr int kMaxImageSide = 16384;

// Pinhole intrinsics shared by both eyes (rectified, parallel cameras).
struct StereoSpec {
  int width = 640;         // pixels
  int height = 480;        // pixels
  double fx = 686.2;       // focal length, pixels
  double fy = 686.2;
  double cx = 319.5;       // principal point, pixels (0,0 = centre of the top-left pixel)
  double cy = 239.5;
  double baseline = 0.12;  // distance between the optical centres, m (right eye at +x of the left)
  // Throws std::invalid_argument naming the field and value.
  void validate() const;
};

struct StereoFrame {
  cv::Mat left;   // CV_8UC3, BGR, height x width
  cv::Mat right;  // CV_8UC3, BGR
  SampleStamp stamp;  // both eyes were exposed at this instant
};

class StereoCamera : public Component {
 public:
  using Component::Component;

  // Valid from configure until cleanup.
  const StereoSpec& spec() const { return spec_; }

  // Fills `frame` with the newest frame. Allowed while inactive or active. kNoData
  // when no frame arrived this tick (frame untouched), kStale when the frame repeats
  // the previous one (same sequence number), kDeviceError on a fault. The images may
  // share memory with the backend's buffers until the next read: clone to keep them.
  // What the backend delivers is checked against the spec: two 8-bit BGR images of
  // spec().width x spec().height, else kDeviceError naming the camera, the eye and
  // both sizes.
  Status read(StereoFrame& frame);

 protected:
  void set_spec(const StereoSpec& spec) {
    spec.validate();
    spec_ = spec;
  }
  virtual Status do_read(StereoFrame& frame) = 0;

 private:
  StereoSpec spec_;
};

inline void StereoSpec::validate() const {
  auto bad = [](const char* field, double v) {
    throw std::invalid_argument(std::string("stereo spec: ") + field + " = " + std::to_string(v) + " is not valid");
  };
  if (width <= 0 || width > kMaxImageSide) bad("width", width);
  if (height <= 0 || height > kMaxImageSide) bad("height", height);
  if (!(fx > 0)) bad("fx", fx);
  if (!(fy > 0)) bad("fy", fy);
  if (!(cx >= -0.5 && cx <= width - 0.5)) bad("cx", cx);
  if (!(cy >= -0.5 && cy <= height - 0.5)) bad("cy", cy);
  if (!(baseline > 0)) bad("baseline", baseline);
}

}  // namespace eyehand::rig
