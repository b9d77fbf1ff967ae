// The streams of one opencv camera component (two for a pair on two devices, one for a
// side-by-side pair or a mono camera), grabbed together each tick with one deadline, and
// their frames' stamps (frame_timing.h).
#pragma once

#include "rig/backends/camera/capture_stream.h"
#include "rig/backends/camera/frame_stamps.h"
#include "rig/backends/camera/frame_timing.h"
#include "rig/status.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <vector>

namespace eyehand::rig::camera {

class CameraStreams {
 public:
  // `what` names the camera in messages ("camera 'stereo'"); `stamps` is a stamps file
  // for a single stream, or empty.
  CameraStreams(std::string what, std::vector<Source> sources, CaptureSettings settings, std::filesystem::path stamps,
                Params section);

  // Opens every stream, asking each device for its size (px). Throws as CaptureStream.
  void open(const std::vector<cv::Size>& sizes);
  // Closes them; a camera that delivered frames says on stderr how they were stamped.
  void close();

  // Asks every stream for its next frame; the deadline for all of them is read_timeout from now.
  void start();
  // The frames start() asked for, one per stream, and their stamps. kNoData naming the
  // source when a stream has none by the deadline or has ended (the others' frames of
  // that tick are dropped, so that no pair mixes ticks); kDeviceError for a frame the
  // source cannot give as BGR or a stamp the stamps file does not have.
  Status finish(std::vector<cv::Mat>& images, std::vector<EyeStamp>& stamps);

  const std::vector<Source>& sources() const { return sources_; }
  const std::vector<std::unique_ptr<CaptureStream>>& streams() const { return streams_; }
  const CaptureSettings& settings() const { return settings_; }
  FrameTiming& timing() { return timing_; }
  const FrameTiming& timing() const { return timing_; }
  std::string sources_text() const;  // "left/%06d.png and right/%06d.png"

 private:
  std::string what_;
  std::vector<Source> sources_;
  CaptureSettings settings_;
  std::filesystem::path stamps_path_;
  Params section_;
  std::vector<std::unique_ptr<CaptureStream>> streams_;
  std::unique_ptr<FrameStampReader> stamps_;
  std::uint64_t frames_of_stream_ = 0;  // frames the first stream delivered: the stamps file's index
  std::chrono::steady_clock::time_point deadline_;
  FrameTiming timing_;
};

}  // namespace eyehand::rig::camera
