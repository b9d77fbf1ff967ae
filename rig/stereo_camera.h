// A stereo camera: two synchronised colour images with one stamp, like the
// Bumblebee2 (two parallel cameras). YARP calls this a frame grabber.
#pragma once

#include "rig/camera.h"
#include "rig/lifecycle.h"
#include "rig/stamp.h"
#include "rig/status.h"

#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>

namespace eyehand::rig {

// Both eyes' intrinsics and the baseline (rectified, parallel cameras): the one pinhole
// stereo type (model/core/pinhole.h), which vision computes with too.
using StereoSpec = StereoIntrinsics;

struct StereoFrame {
  cv::Mat left;   // CV_8UC3, BGR, height x width
  cv::Mat right;  // CV_8UC3, BGR
  SampleStamp stamp;  // both eyes were exposed at this instant
  // The part of each image that holds what the camera saw: the whole image, unless
  // regions of interest were asked for (StereoCamera::request_regions) and the backend
  // delivers only those; pixels outside are undefined.
  cv::Rect left_valid, right_valid;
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

  // Regions of interest for the next read only (px, each eye's image coordinates), as
  // industrial cameras read out only an area of interest: a backend that offers them
  // (supports_regions()) delivers only these parts of each eye and says so in
  // StereoFrame::left_valid / right_valid. Empty rectangles ask for the whole images.
  // Every read takes whole images again unless asked before it, so a reader that never
  // asks is never given part of a frame. A backend without them delivers whole images.
  void request_regions(const cv::Rect& left, const cv::Rect& right) {
    requested_left_ = left;
    requested_right_ = right;
  }
  virtual bool supports_regions() const { return false; }

 protected:
  const cv::Rect& requested_left() const { return requested_left_; }
  const cv::Rect& requested_right() const { return requested_right_; }
  void set_spec(const StereoSpec& spec) {
    spec.validate();
    spec_ = spec;
  }
  virtual Status do_read(StereoFrame& frame) = 0;

 private:
  StereoSpec spec_;
  cv::Rect requested_left_, requested_right_;
};

}  // namespace eyehand::rig
