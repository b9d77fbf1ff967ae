// The OpenCV camera module's entry: the backend (opencv_camera_backend.h) and the MP4 writer.
#include "rig/backends/camera/camera_module.h"

#include "rig/backends/camera/opencv_camera_backend.h"

#include <opencv2/videoio.hpp>

namespace eyehand::rig {
namespace {

class Mp4Writer final : public VideoFileWriter {
 public:
  bool open(const std::string& file, double fps, cv::Size size) {
    return video_.open(file, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size);
  }
  void write(const cv::Mat& bgr) override { video_.write(bgr); }
  void close() override { video_.release(); }

 private:
  cv::VideoWriter video_;
};

std::unique_ptr<VideoFileWriter> open_h264_mp4(const std::string& file, double fps, cv::Size size) {
  auto writer = std::make_unique<Mp4Writer>();
  if (!writer->open(file, fps, size)) return nullptr;
  return writer;
}

}  // namespace
}  // namespace eyehand::rig

extern "C" __attribute__((visibility("default"))) const eyehand::rig::OpencvCameraModuleV1* eyehand_opencv_camera_v1() {
  static const eyehand::rig::OpencvCameraModuleV1 table{eyehand::rig::OpencvCameraModuleV1::kVersion,
                                                       &eyehand::rig::make_opencv_camera_backend,
                                                       &eyehand::rig::open_h264_mp4};
  return &table;
}
