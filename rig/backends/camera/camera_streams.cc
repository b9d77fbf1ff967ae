#include "rig/backends/camera/camera_streams.h"

#include <cstdio>

namespace eyehand::rig::camera {

CameraStreams::CameraStreams(std::string what, std::vector<Source> sources, CaptureSettings settings,
                             std::filesystem::path stamps, Params section)
    : what_(std::move(what)), sources_(std::move(sources)), settings_(std::move(settings)),
      stamps_path_(std::move(stamps)), section_(std::move(section)) {}

void CameraStreams::open(const std::vector<cv::Size>& sizes) {
  streams_.clear();
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    streams_.push_back(std::make_unique<CaptureStream>(what_, sources_[i], settings_, sizes[i], section_));
  }
  // The producer writes a frame's stamp before the frame, and the open above has read
  // the first frame: its stamp is in the file by now.
  stamps_.reset();
  if (!stamps_path_.empty()) stamps_ = std::make_unique<FrameStampReader>(stamps_path_);
  frames_of_stream_ = 0;
  timing_ = FrameTiming();
}

void CameraStreams::close() {
  if (!streams_.empty() && timing_.frames() > 0) {
    std::fprintf(stderr, "eyehand: %s: %s\n", what_.c_str(), timing_.summary().c_str());
  }
  streams_.clear();
  stamps_.reset();
}

void CameraStreams::start() {
  for (auto& s : streams_) s->request();
  deadline_ = std::chrono::steady_clock::now() +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(settings_.read_timeout_s));
}

std::string CameraStreams::sources_text() const {
  std::string s;
  for (const Source& source : sources_) s += (s.empty() ? "" : " and ") + source.label;
  return s;
}

Status CameraStreams::finish(std::vector<cv::Mat>& images, std::vector<EyeStamp>& stamps) {
  std::vector<std::optional<Grab>> grabs;
  for (auto& s : streams_) grabs.push_back(s->take(deadline_));
  const std::int64_t first_grab_ns = grabs[0] ? grabs[0]->grab_ns : 0;
  images.assign(streams_.size(), cv::Mat());
  stamps.assign(streams_.size(), EyeStamp());
  for (std::size_t i = 0; i < streams_.size(); ++i) {
    if (!grabs[i]) {
      char timeout[32];
      std::snprintf(timeout, sizeof timeout, "%g", settings_.read_timeout_s);
      return {StatusCode::kNoData, what_ + ": no frame from " + sources_[i].label + " within read_timeout (" + timeout + " s)"};
    }
  }
  for (std::size_t i = 0; i < streams_.size(); ++i) {
    Grab& g = *grabs[i];
    if (!g.ok) {
      return {g.fault ? StatusCode::kDeviceError : StatusCode::kNoData, what_ + ": " + sources_[i].label + ": " + g.error};
    }
    images[i] = std::move(g.image);
    stamps[i] = eye_stamp(g.grab_ns, g.driver_ns);
  }
  if (stamps_) {  // the frame's own stamp, from beside the stream
    std::int64_t ns = 0;
    std::string why;
    if (!stamps_->stamp_of(frames_of_stream_, settings_.read_timeout_s, ns, why)) {
      ++frames_of_stream_;
      return {StatusCode::kDeviceError, what_ + ": " + why};
    }
    stamps[0] = EyeStamp{ns, StampSource::kStampsFile, first_grab_ns - ns, false};
  }
  ++frames_of_stream_;
  for (const EyeStamp& s : stamps) timing_.add_frame(s);
  return Status::ok();
}

}  // namespace eyehand::rig::camera
