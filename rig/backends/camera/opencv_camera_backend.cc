#include "rig/backends/camera/opencv_camera_backend.h"

#include "rig/backends/camera/frame_stamps.h"
#include "rig/backends/camera/stereo_calibration.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::rig {
namespace {
namespace fs = std::filesystem;

struct Source {
  std::string label;  // as the rig file gave it, for messages
  std::string target; // what VideoCapture opens: a resolved path or a pipeline
  int index = -1;     // a device index instead of a path
};

int api_from_name(const Params& p, const std::string& name) {
  if (name == "any") return cv::CAP_ANY;
  if (name == "v4l2") return cv::CAP_V4L2;
  if (name == "ffmpeg") return cv::CAP_FFMPEG;
  if (name == "gstreamer") return cv::CAP_GSTREAMER;
  if (name == "images") return cv::CAP_IMAGES;
  p.fail("api", "unknown '" + name + "' (any, v4l2, ffmpeg, gstreamer, images)");
}

// "scheme:..." with a scheme of two or more letters (so not a Windows drive, nor a path).
bool is_url(const std::string& s) {
  const auto colon = s.find(':');
  if (colon == std::string::npos || colon < 2) return false;
  return std::all_of(s.begin(), s.begin() + static_cast<long>(colon), [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; });
}

Source read_source(const Params& p, const std::string& key, int api) {
  Source s;
  s.label = p.require<std::string>(key);
  if (s.label.empty()) p.fail(key, "expected a device index, a path or a pipeline, got an empty string");
  if (s.label.find_first_not_of("0123456789") == std::string::npos && s.label.size() < 4) {
    s.index = std::stoi(s.label);
  } else if (api == cv::CAP_GSTREAMER) {
    s.target = s.label;  // a pipeline, not a path
  } else if (is_url(s.label)) {
    s.target = s.label;  // rtsp://..., http://..., unix:/path: FFmpeg's protocols, not files
  } else {
    s.target = p.require_path(key).string();
  }
  return s;
}

// OpenCV 4's FFmpeg capture takes its open options only from this variable
// ("key;value|key;value", e.g. input_format;mjpeg|probesize;32): set for one open, then
// put back as it was.
class ScopedFfmpegOptions {
 public:
  explicit ScopedFfmpegOptions(const std::string& options) : active_(!options.empty()) {
    if (!active_) return;
    if (const char* old = std::getenv(kName)) old_ = old;
    ::setenv(kName, options.c_str(), 1);
  }
  ~ScopedFfmpegOptions() {
    if (!active_) return;
    if (old_) ::setenv(kName, old_->c_str(), 1); else ::unsetenv(kName);
  }
  ScopedFfmpegOptions(const ScopedFfmpegOptions&) = delete;
  ScopedFfmpegOptions& operator=(const ScopedFfmpegOptions&) = delete;

 private:
  static constexpr const char* kName = "OPENCV_FFMPEG_CAPTURE_OPTIONS";
  bool active_;
  std::optional<std::string> old_;
};

std::int64_t host_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

class OpenCvStereoCamera final : public StereoCamera {
 public:
  explicit OpenCvStereoCamera(const ComponentContext& ctx) : StereoCamera(ctx.name) {
    const Params& p = ctx.params;
    api_name_ = p.get<std::string>("api", "any");
    api_ = api_from_name(p, api_name_);
    const bool two = p.has("left") || p.has("right");
    if (p.has("source") == two) {
      p.fail("source", "give either source: (one stream, both eyes side by side) or left: and right: (two streams)");
    }
    if (two) {
      sources_ = {read_source(p, "left", api_), read_source(p, "right", api_)};
    } else {
      sources_ = {read_source(p, "source", api_)};
    }
    ffmpeg_options_ = p.get<std::string>("ffmpeg_options", "");
    if (!ffmpeg_options_.empty() && api_ != cv::CAP_FFMPEG) p.fail("ffmpeg_options", "only with api: ffmpeg");
    if (p.has("stamps")) {
      if (two) p.fail("stamps", "a stamps file goes with one stream (source:), not with left: and right:");
      stamps_path_ = p.require_path("stamps");
    }
    open_timeout_s_ = p.get_in<double>("open_timeout", 5.0, 0.01, 600.0, "s");
    read_timeout_s_ = p.get_in<double>("read_timeout", 1.0, 0.01, 600.0, "s");
    const int width = p.get_in<int>("width", 0, 0, kMaxImageSide, "px");
    const int height = p.get_in<int>("height", 0, 0, kMaxImageSide, "px");
    if (p.has("calibration")) {
      read_calibration(p, cv::Size(width, height));
      for (const char* key : {"fx", "fy", "cx", "cy", "baseline"}) {
        if (p.has(key)) p.fail(key, "given beside a calibration: the rectified intrinsics are the calibration's");
      }
      if ((width && width != spec_.width) || (height && height != spec_.height)) {
        p.fail("width", "the calibration is for " + std::to_string(spec_.width) + "x" + std::to_string(spec_.height) +
                            " images, the rig file says " + std::to_string(width) + "x" + std::to_string(height));
      }
    } else {
      if (!width || !height) p.fail(width ? "height" : "width", "missing: the size of one eye's image, px");
      spec_.width = width;
      spec_.height = height;
      spec_.fx = p.require<double>("fx");
      spec_.fy = p.get<double>("fy", spec_.fx);
      spec_.cx = p.get<double>("cx", 0.5 * (width - 1));
      spec_.cy = p.get<double>("cy", 0.5 * (height - 1));
      spec_.baseline = p.require<double>("baseline");
    }
    p.finish();
    try {
      spec_.validate();
    } catch (const std::invalid_argument& e) {
      p.fail("", e.what());
    }
  }

  // A tick (the backend's step): the next frame of every stream.
  void on_step() {
    grabbed_once_ = true;
    grab_next();
  }

 protected:
  void do_configure() override {
    set_spec(spec_);
    captures_.clear();
    captures_.resize(sources_.size());
    raw_.assign(sources_.size(), cv::Mat());
    std::vector<int> params;
    if (api_ == cv::CAP_FFMPEG || api_ == cv::CAP_GSTREAMER) {
      params = {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, static_cast<int>(std::lround(open_timeout_s_ * 1e3)),
                cv::CAP_PROP_READ_TIMEOUT_MSEC, static_cast<int>(std::lround(read_timeout_s_ * 1e3))};
    }
    for (std::size_t i = 0; i < sources_.size(); ++i) {
      const Source& s = sources_[i];
      bool opened = false;
      try {
        const ScopedFfmpegOptions options(ffmpeg_options_);
        opened = s.index >= 0 ? captures_[i].open(s.index, api_, params) : captures_[i].open(s.target, api_, params);
      } catch (const cv::Exception& e) {
        throw std::runtime_error("camera '" + name() + "': cannot open " + s.label + ": " + e.what());
      }
      if (!opened || !captures_[i].isOpened()) {
        captures_.clear();
        throw std::runtime_error("camera '" + name() + "': cannot open " + s.label + " (api " + api_name_ + ")");
      }
      if (s.index >= 0 || s.target.rfind("/dev/", 0) == 0) {  // a device: ask for the size (it may refuse)
        captures_[i].set(cv::CAP_PROP_FRAME_WIDTH, sources_.size() == 1 ? 2 * spec_.width : spec_.width);
        captures_[i].set(cv::CAP_PROP_FRAME_HEIGHT, spec_.height);
      }
    }
    if (calibration_) maps_ = camera::rectification_maps(*calibration_);
    // The producer writes a frame's stamp before the frame, and the open above has read
    // the first frame: its stamp is in the file by now.
    stamps_.reset();
    if (!stamps_path_.empty()) stamps_ = std::make_unique<camera::FrameStampReader>(stamps_path_);
    sequence_ = 0;
    fresh_ = false;
    grabbed_once_ = false;
  }

  void do_cleanup() override {
    captures_.clear();
    stamps_.reset();
    maps_.reset();
  }

  Status do_read(StereoFrame& frame) override {
    if (!grabbed_once_) {  // read before the first step: the first frame now
      grabbed_once_ = true;
      grab_next();
    }
    if (!pending_) return pending_;
    frame = frame_;
    if (!fresh_) {
      return {StatusCode::kStale, "camera '" + name() + "': no new frame since sequence " + std::to_string(sequence_)};
    }
    fresh_ = false;
    return Status::ok();
  }

 private:
  // The next frame of every stream, grabbed together; read() hands it over.
  void grab_next() {
    bool grabbed = true;
    for (auto& c : captures_) grabbed = c.grab() && grabbed;  // all grabs first: the pair as close as can be
    std::int64_t stamp = host_now_ns();
    if (!grabbed) {
      pending_ = {StatusCode::kNoData, "camera '" + name() + "': no frame from " + sources_text() +
                                           " (the end of the stream, or nothing within read_timeout)"};
      return;
    }
    for (std::size_t i = 0; i < captures_.size(); ++i) {
      if (!captures_[i].retrieve(raw_[i]) || raw_[i].empty()) {
        pending_ = {StatusCode::kNoData, "camera '" + name() + "': " + sources_[i].label + " gave an empty frame"};
        return;
      }
      if (raw_[i].type() == CV_8UC1) cv::cvtColor(raw_[i], raw_[i], cv::COLOR_GRAY2BGR);
      if (raw_[i].type() != CV_8UC3) {
        pending_ = {StatusCode::kDeviceError, "camera '" + name() + "': " + sources_[i].label +
                                                  " gives images of OpenCV type " + std::to_string(raw_[i].type()) +
                                                  ", expected 8-bit BGR or grey"};
        return;
      }
    }
    if (stamps_) {  // the frame's own stamp, from beside the stream
      std::string why;
      if (!stamps_->stamp_of(sequence_, read_timeout_s_, stamp, why)) {
        pending_ = {StatusCode::kDeviceError, "camera '" + name() + "': " + why};
        return;
      }
    }
    const int w = spec().width, h = spec().height;
    cv::Mat eyes[2];
    if (captures_.size() == 1) {
      const cv::Mat& both = raw_[0];
      if (both.cols != 2 * w || both.rows != h) {
        pending_ = {StatusCode::kDeviceError, "camera '" + name() + "': " + sources_[0].label + " gives " +
                                                  std::to_string(both.cols) + "x" + std::to_string(both.rows) +
                                                  " frames; side by side needs " + std::to_string(2 * w) + "x" +
                                                  std::to_string(h)};
        return;
      }
      eyes[0] = both(cv::Rect(0, 0, w, h));
      eyes[1] = both(cv::Rect(w, 0, w, h));
    } else {
      eyes[0] = raw_[0];
      eyes[1] = raw_[1];
    }
    cv::Mat* out[2] = {&frame_.left, &frame_.right};
    for (int e = 0; e < 2; ++e) {
      if (eyes[e].cols != w || eyes[e].rows != h) {
        pending_ = {StatusCode::kDeviceError, "camera '" + name() + "': the " + (e ? "right" : "left") + " image is " +
                                                  std::to_string(eyes[e].cols) + "x" + std::to_string(eyes[e].rows) +
                                                  ", the spec " + std::to_string(w) + "x" + std::to_string(h)};
        return;
      }
      if (maps_) {
        cv::remap(eyes[e], *out[e], e ? maps_->right_x : maps_->left_x, e ? maps_->right_y : maps_->left_y,
                  cv::INTER_LINEAR);
      } else {
        eyes[e].copyTo(*out[e]);  // own, continuous buffers: the next grab overwrites the stream's
      }
    }
    frame_.stamp.time_ns = stamp;
    frame_.stamp.domain = ClockDomain::kHostSteady;
    frame_.stamp.sequence = ++sequence_;
    pending_ = Status::ok();
    fresh_ = true;
  }

  // `calibration:` a FileStorage file, or {left, right} ROS camera_info files.
  void read_calibration(const Params& p, cv::Size size) {
    try {
      if (p.node()["calibration"].IsMap()) {
        const Params c = p.section("calibration");
        const fs::path left = c.require_path("left"), right = c.require_path("right");
        c.finish();
        calibration_ = camera::read_ros_camera_info_pair(left, right);
      } else {
        calibration_ = camera::read_opencv_stereo_calibration(p.require_path("calibration"), size);
      }
      spec_ = calibration_->rectified();
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      p.fail("calibration", e.what());
    }
  }

  std::string sources_text() const {
    return sources_.size() == 1 ? sources_[0].label : sources_[0].label + " and " + sources_[1].label;
  }

  std::vector<Source> sources_;
  std::string api_name_;
  int api_ = cv::CAP_ANY;
  std::string ffmpeg_options_;
  fs::path stamps_path_;
  std::unique_ptr<camera::FrameStampReader> stamps_;
  double open_timeout_s_ = 5.0, read_timeout_s_ = 1.0;
  StereoSpec spec_;
  std::optional<camera::StereoCalibration> calibration_;
  std::optional<camera::RectificationMaps> maps_;
  std::vector<cv::VideoCapture> captures_;
  std::vector<cv::Mat> raw_;
  StereoFrame frame_;
  Status pending_ = Status::ok();
  std::uint64_t sequence_ = 0;
  bool fresh_ = false, grabbed_once_ = false;
};

class OpenCvCameraBackend final : public Backend {
 public:
  explicit OpenCvCameraBackend(const BackendContext& ctx) { ctx.params.finish(); }

  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    if (camera_) ctx.params.fail("backend", "one opencv backend reads one stereo camera; '" + camera_->name() + "' uses it");
    auto c = std::make_unique<OpenCvStereoCamera>(ctx);
    camera_ = c.get();
    return c;
  }

  // A tick: the camera's next frame.
  Status step() override {
    if (camera_ && camera_->is_active()) camera_->on_step();
    return Status::ok();
  }

 private:
  OpenCvStereoCamera* camera_ = nullptr;
};

}  // namespace

std::unique_ptr<Backend> make_opencv_camera_backend(const BackendContext& context) {
  return std::make_unique<OpenCvCameraBackend>(context);
}

}  // namespace eyehand::rig
