// The OpenCV camera backend and MP4 writing, as an eyehand module (libeyehand_opencv_camera.so;
// model/core/module_library.h says why): OpenCV's video I/O brings FFmpeg and GStreamer, which
// only a rig with an OpenCV camera and `eyehand view` need. eyehand_rig loads it the first time
// a rig names the "opencv" backend or a video is written; nothing else links videoio.
#pragma once

#include "rig/backend.h"

#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace eyehand::rig {

// A video file written frame by frame: H.264 in MP4 through OpenCV's FFmpeg backend.
class VideoFileWriter {
 public:
  virtual ~VideoFileWriter() = default;
  // `bgr` must have the size the writer was opened with.
  virtual void write(const cv::Mat& bgr) = 0;
  // Finishes the file (its index and trailer); the writer writes nothing after.
  virtual void close() = 0;
};

struct OpencvCameraModuleV1 {
  static constexpr int kVersion = 1;
  int version;
  std::unique_ptr<Backend> (*make_backend)(const BackendContext& context);
  // nullptr when FFmpeg cannot write H.264 of that size to `file` on this machine.
  std::unique_ptr<VideoFileWriter> (*open_h264_mp4)(const std::string& file, double fps, cv::Size size);
};

// The module's table, loading it the first time. Throws std::runtime_error naming the module
// when it cannot be loaded.
const OpencvCameraModuleV1& opencv_camera_module();

}  // namespace eyehand::rig

// The module's one exported symbol.
extern "C" const eyehand::rig::OpencvCameraModuleV1* eyehand_opencv_camera_v1();
