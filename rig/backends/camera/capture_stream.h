// One OpenCV VideoCapture, as the opencv cameras read it: opened from a rig file's source
// with its capture keys, and read on a worker thread of its own, so that a wait for a
// frame has a deadline whatever the API. OpenCV's own read timeouts cover FFmpeg and
// GStreamer only, and FFmpeg's does not interrupt a read blocked on a named pipe (a grab
// on a silent pipe outlived a 1.2 s FFmpeg read timeout); V4L2 waits up to 10 s in
// select() (OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT), a stalled GStreamer pipeline forever.
// The worker grabs only when asked (one frame per tick, as the camera's buffer holds
// them), stamps the grab on the host's steady clock and, on V4L2, reads the driver's
// buffer time too (CAP_PROP_POS_MSEC: when the frame was captured, before it waited in
// the driver's queue).
#pragma once

#include "rig/params.h"

#include <opencv2/core.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace eyehand::rig::camera {

std::int64_t host_now_ns();  // the host's steady clock (CLOCK_MONOTONIC), ns

struct Source {
  std::string label;  // as the rig file gave it, for messages
  std::string target; // what VideoCapture opens: a resolved path, a URL or a pipeline
  int index = -1;     // a device index instead of a path
};

// The keys of a camera section that say how its streams are opened and read.
struct CaptureSettings {
  std::string api_name = "any";   // api: any | v4l2 | ffmpeg | gstreamer | images
  int api = 0;                    // cv::CAP_ANY ...
  std::string ffmpeg_options;     // OPENCV_FFMPEG_CAPTURE_OPTIONS for the open (api ffmpeg)
  double open_timeout_s = 5.0;
  double read_timeout_s = 1.0;    // a grab that has not returned by then is no frame this tick
  // Device controls, set at open and read back (each one the source refuses, or gives
  // otherwise than asked, is an error naming the key):
  std::optional<double> exposure_s;  // V4L2 manual exposure, s (exposure_absolute, 100 us units)
  bool auto_exposure = false;        // exposure: auto (V4L2 aperture priority)
  std::optional<double> gain;        // the device's own gain units
  std::optional<double> fps;         // frames per second
  std::string fourcc;                // pixel format, four characters (MJPG, YUYV, ...)
  std::optional<int> buffer_size;    // driver buffers (V4L2: 1 to 10)
};

// Reads api, ffmpeg_options, open_timeout, read_timeout, exposure, gain, fps, fourcc and
// buffer_size from a camera section. Throws ConfigError naming the key.
CaptureSettings read_capture_settings(const Params& p);

// A device index ("0"), a path (relative to the rig file; an image sequence as a printf
// pattern), a URL FFmpeg opens or a GStreamer pipeline, from `key`. Throws ConfigError.
Source read_source(const Params& p, const std::string& key, int api);

struct Grab {
  bool ok = false;
  std::string error;            // why not, when !ok
  bool fault = false;           // !ok because the source gave something unusable (not merely nothing)
  cv::Mat image;                // 8-bit BGR (grey sources converted), as the source gave it
  std::int64_t grab_ns = 0;     // host steady clock when grab() returned
  std::optional<std::int64_t> driver_ns;  // the driver's buffer time (V4L2), ns on its clock
};

class CaptureStream {
 public:
  // Opens `source` (a device is asked for `size`, px, when it is not empty), applies the
  // device controls and starts the worker. Throws std::runtime_error naming `what` (the
  // camera) and the source when it does not open, ConfigError through `section` naming
  // the key of a control the source refuses or does not keep.
  CaptureStream(std::string what, Source source, const CaptureSettings& settings, cv::Size size, const Params& section);
  // Waits for a grab under way (up to FFmpeg's own read timeout, twice read_timeout and at
  // least 1 s more, and half a second); one that has still not returned is left running
  // with its capture, never destroyed under itself (said on stderr).
  ~CaptureStream();
  CaptureStream(const CaptureStream&) = delete;
  CaptureStream& operator=(const CaptureStream&) = delete;

  // Asks for the next frame, unless a grab is under way or its frame was not taken yet.
  void request();
  // The frame asked for, waiting until `deadline`; nullopt when it is still being
  // grabbed then (it stays asked for: the next take() may get it).
  std::optional<Grab> take(std::chrono::steady_clock::time_point deadline);

  const std::string& label() const { return source_.label; }
  // OpenCV's name for the API that opened it ("V4L2", "FFMPEG", "CV_IMAGES", ...).
  const std::string& api_name() const { return api_name_; }
  // The frame size the source reports at open, px; 0x0 when it does not say.
  cv::Size reported_size() const { return reported_size_; }

 private:
  struct Shared;
  std::string what_;
  Source source_;
  double join_wait_s_ = 1.0;
  std::string api_name_;
  cv::Size reported_size_;
  std::shared_ptr<Shared> shared_;
  std::thread worker_;
};

}  // namespace eyehand::rig::camera
