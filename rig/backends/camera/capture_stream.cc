#include "rig/backends/camera/capture_stream.h"
#include "model/core/number_text.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace eyehand::rig::camera {
namespace {

constexpr double kV4l2ExposureUnit_s = 100e-6;  // V4L2_CID_EXPOSURE_ABSOLUTE counts 100 us
constexpr int kV4l2ExposureManual = 1, kV4l2ExposureAperturePriority = 3;  // V4L2_CID_EXPOSURE_AUTO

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

std::string fourcc_text(double code) {
  const auto c = static_cast<std::uint32_t>(code);
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char ch = static_cast<char>((c >> (8 * i)) & 0xff);
    s += std::isprint(static_cast<unsigned char>(ch)) ? ch : '?';
  }
  return s;
}

// Sets the controls the rig file asks for, in the order V4L2 needs (the format first,
// since changing it restarts the stream), and reads each back.
void apply_controls(cv::VideoCapture& c, const CaptureSettings& s, const std::string& source, const Params& p) {
  const std::string api = c.getBackendName();
  const bool v4l2 = api == "V4L2";
  const std::string where = source + " (OpenCV backend " + api + ")";
  auto set = [&](const char* key, int prop, double value, const std::string& shown) {
    bool accepted = false;
    try {
      accepted = c.set(prop, value);
    } catch (const cv::Exception& e) {
      p.fail(key, where + " refused " + shown + ": " + e.what());
    }
    if (!accepted) {
      p.fail(key, where + " refused " + shown + (v4l2 ? " (v4l2-ctl --list-ctrls-menus lists what the device offers)"
                                                   : ": only V4L2 devices take the device controls here; a GStreamer "
                                                     "pipeline sets them in its source element"));
    }
  };
  auto kept = [&](const char* key, double got, bool ok, const std::string& asked) {
    if (!ok) p.fail(key, where + " was asked for " + asked + " and gives " + exact_number(got) + "; ask for a value the device offers");
  };
  if (!s.fourcc.empty()) {
    const int code = cv::VideoWriter::fourcc(s.fourcc[0], s.fourcc[1], s.fourcc[2], s.fourcc[3]);
    set("fourcc", cv::CAP_PROP_FOURCC, code, "pixel format " + s.fourcc);
    const double got = c.get(cv::CAP_PROP_FOURCC);
    if (static_cast<int>(got) != code) {
      p.fail("fourcc", where + " was asked for pixel format " + s.fourcc + " and gives " + fourcc_text(got) +
                           " (v4l2-ctl --list-formats-ext lists what the device offers)");
    }
  }
  if (s.fps) {
    set("fps", cv::CAP_PROP_FPS, *s.fps, exact_number(*s.fps) + " frames per second");
    const double got = c.get(cv::CAP_PROP_FPS);
    kept("fps", got, std::abs(got - *s.fps) <= 0.01 * *s.fps + 0.01, exact_number(*s.fps) + " frames per second");
  }
  if (s.buffer_size) {
    set("buffer_size", cv::CAP_PROP_BUFFERSIZE, *s.buffer_size, std::to_string(*s.buffer_size) + " buffers");
    const double got = c.get(cv::CAP_PROP_BUFFERSIZE);
    kept("buffer_size", got, static_cast<int>(got) == *s.buffer_size, std::to_string(*s.buffer_size) + " buffers");
  }
  if (s.exposure_s || s.auto_exposure) {
    if (!v4l2) {
      p.fail("exposure", where + ": exposure is set on V4L2 devices only (its unit is theirs, 100 us); a GStreamer "
                                 "pipeline sets it in its source element");
    }
    if (s.auto_exposure) {
      set("exposure", cv::CAP_PROP_AUTO_EXPOSURE, kV4l2ExposureAperturePriority, "automatic exposure");
    } else {
      const double units = std::round(*s.exposure_s / kV4l2ExposureUnit_s);
      set("exposure", cv::CAP_PROP_AUTO_EXPOSURE, kV4l2ExposureManual, "manual exposure");
      set("exposure", cv::CAP_PROP_EXPOSURE, units, "an exposure of " + exact_number(*s.exposure_s) + " s");
      const double got = c.get(cv::CAP_PROP_EXPOSURE);
      kept("exposure", got * kV4l2ExposureUnit_s, std::abs(got - units) <= 1, exact_number(*s.exposure_s) + " s");
    }
  }
  if (s.gain) {
    set("gain", cv::CAP_PROP_GAIN, *s.gain, "a gain of " + exact_number(*s.gain));
    const double got = c.get(cv::CAP_PROP_GAIN);
    kept("gain", got, std::abs(got - *s.gain) <= 0.5, "a gain of " + exact_number(*s.gain));
  }
}

}  // namespace

std::int64_t host_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

CaptureSettings read_capture_settings(const Params& p) {
  CaptureSettings s;
  s.api_name = p.get<std::string>("api", "any");
  s.api = api_from_name(p, s.api_name);
  s.ffmpeg_options = p.get<std::string>("ffmpeg_options", "");
  if (!s.ffmpeg_options.empty() && s.api != cv::CAP_FFMPEG) p.fail("ffmpeg_options", "only with api: ffmpeg");
  s.open_timeout_s = p.get_in<double>("open_timeout", 5.0, 0.01, 600.0, "s");
  s.read_timeout_s = p.get_in<double>("read_timeout", 1.0, 0.01, 600.0, "s");
  if (p.has("exposure")) {
    if (p.node()["exposure"].IsScalar() && p.node()["exposure"].Scalar() == "auto") {
      p.get<std::string>("exposure", "");
      s.auto_exposure = true;
    } else {
      s.exposure_s = p.get_in<double>("exposure", 0.01, 1e-4, 10.0, "s (or auto)");
    }
  }
  if (p.has("gain")) s.gain = p.get_in<double>("gain", 0.0, 0.0, 1e6, "the device's units");
  if (p.has("fps")) s.fps = p.get_in<double>("fps", 30.0, 0.1, 1000.0, "frames per second");
  s.fourcc = p.get<std::string>("fourcc", "");
  if (!s.fourcc.empty() && (s.fourcc.size() != 4 || !std::all_of(s.fourcc.begin(), s.fourcc.end(), [](char c) {
                              return std::isprint(static_cast<unsigned char>(c)) != 0;
                            }))) {
    p.fail("fourcc", "'" + s.fourcc + "': expected four characters, e.g. MJPG or YUYV");
  }
  if (p.has("buffer_size")) s.buffer_size = p.get_in<int>("buffer_size", 4, 1, 64, "buffers");
  return s;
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

// What the worker and the camera share. The worker holds it too, so that a worker left
// running in a grab that never returns still owns a live capture.
struct CaptureStream::Shared {
  std::mutex mutex;
  std::condition_variable changed;
  cv::VideoCapture capture;  // touched by the worker only, once it runs
  bool driver_stamps = false;
  bool requested = false, busy = false, done = false, quit = false;
  Grab result;

  Grab grab() {
    Grab g;
    bool grabbed = false;
    try {
      grabbed = capture.grab();
      g.grab_ns = host_now_ns();
      if (grabbed && driver_stamps) {
        // V4L2's buffer timestamp, ms; 0 before the first frame.
        const double ms = capture.get(cv::CAP_PROP_POS_MSEC);
        if (ms > 0 && std::isfinite(ms)) g.driver_ns = std::llround(ms * 1e6);
      }
      if (grabbed && !capture.retrieve(g.image)) g.image.release();
    } catch (const cv::Exception& e) {
      g.error = std::string("OpenCV: ") + e.what();
      g.fault = true;
      return g;
    }
    if (!grabbed) {
      g.error = "no frame (the end of the stream, or the source stopped)";
    } else if (g.image.empty()) {
      g.error = "gave an empty frame";
    } else {
      if (g.image.type() == CV_8UC1) cv::cvtColor(g.image, g.image, cv::COLOR_GRAY2BGR);
      if (g.image.type() != CV_8UC3) {
        g.error = "gives images of OpenCV type " + std::to_string(g.image.type()) + ", expected 8-bit BGR or grey";
        g.fault = true;
      } else {
        g.ok = true;
      }
    }
    return g;
  }

  void work() {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return requested || quit; });
      if (quit) return;
      requested = false;
      busy = true;
      lock.unlock();
      Grab g = grab();
      lock.lock();
      busy = false;
      done = true;
      result = std::move(g);
      changed.notify_all();
    }
  }
};

CaptureStream::CaptureStream(std::string what, Source source, const CaptureSettings& settings, cv::Size size,
                             const Params& section)
    : what_(std::move(what)), source_(std::move(source)), shared_(std::make_shared<Shared>()) {
  // The deadline is the worker's; FFmpeg's own read timeout is a backstop behind it, long
  // enough that a short stall does not end FFmpeg's stream and short enough that a dead
  // stream lets the worker go.
  const double backstop_s = settings.read_timeout_s + std::max(1.0, settings.read_timeout_s);
  join_wait_s_ = backstop_s + 0.5;
  std::vector<int> params;
  if (settings.api == cv::CAP_FFMPEG || settings.api == cv::CAP_GSTREAMER) {
    params = {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, static_cast<int>(std::lround(settings.open_timeout_s * 1e3)),
              cv::CAP_PROP_READ_TIMEOUT_MSEC, static_cast<int>(std::lround(backstop_s * 1e3))};
  }
  cv::VideoCapture& c = shared_->capture;
  bool opened = false;
  try {
    const ScopedFfmpegOptions options(settings.ffmpeg_options);
    opened = source_.index >= 0 ? c.open(source_.index, settings.api, params) : c.open(source_.target, settings.api, params);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(what_ + ": cannot open " + source_.label + ": " + e.what());
  }
  if (!opened || !c.isOpened()) {
    throw std::runtime_error(what_ + ": cannot open " + source_.label + " (api " + settings.api_name + ")");
  }
  api_name_ = c.getBackendName();
  shared_->driver_stamps = api_name_ == "V4L2";
  if (!size.empty() && (source_.index >= 0 || source_.target.rfind("/dev/", 0) == 0)) {  // a device: ask (it may refuse)
    c.set(cv::CAP_PROP_FRAME_WIDTH, size.width);
    c.set(cv::CAP_PROP_FRAME_HEIGHT, size.height);
  }
  apply_controls(c, settings, source_.label, section);
  reported_size_ = {static_cast<int>(c.get(cv::CAP_PROP_FRAME_WIDTH)), static_cast<int>(c.get(cv::CAP_PROP_FRAME_HEIGHT))};
  if (reported_size_.width <= 0 || reported_size_.height <= 0) reported_size_ = {};
  worker_ = std::thread([shared = shared_] { shared->work(); });
}

CaptureStream::~CaptureStream() {
  std::unique_lock<std::mutex> lock(shared_->mutex);
  shared_->quit = true;
  shared_->changed.notify_all();
  const bool idle = shared_->changed.wait_for(lock, std::chrono::duration<double>(join_wait_s_),
                                              [&] { return !shared_->busy; });
  lock.unlock();
  if (idle) {
    worker_.join();
  } else {
    std::fprintf(stderr, "eyehand: %s: %s has not returned from a grab; it is left running, not destroyed\n",
                 what_.c_str(), source_.label.c_str());
    worker_.detach();
  }
}

void CaptureStream::request() {
  const std::lock_guard<std::mutex> lock(shared_->mutex);
  if (shared_->busy || shared_->done || shared_->requested) return;
  shared_->requested = true;
  shared_->changed.notify_all();
}

std::optional<Grab> CaptureStream::take(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(shared_->mutex);
  if (!shared_->changed.wait_until(lock, deadline, [&] { return shared_->done; })) return std::nullopt;
  shared_->done = false;
  return std::move(shared_->result);
}

}  // namespace eyehand::rig::camera
