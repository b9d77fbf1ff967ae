// The opencv stereo camera: one side-by-side stream or two streams, calibrated and
// rectified, each pair's left-right gap measured against max_pair_gap.
#include "rig/backends/camera/camera_streams.h"
#include "rig/backends/camera/opencv_cameras.h"
#include "rig/backends/camera/stereo_calibration.h"

#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::rig::camera {
namespace {
namespace fs = std::filesystem;

std::string size_text(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

std::string ms_text(std::int64_t ns) {
  char s[32];
  std::snprintf(s, sizeof s, "%.2f ms", static_cast<double>(ns) * 1e-6);
  return s;
}

class OpenCvStereoCamera final : public StereoCamera, public GrabbingCamera {
 public:
  OpenCvStereoCamera(const ComponentContext& ctx, double tick_seconds) : StereoCamera(ctx.name), params_(ctx.params) {
    const Params& p = ctx.params;
    const CaptureSettings settings = read_capture_settings(p);
    const bool two = p.has("left") || p.has("right");
    if (p.has("source") == two) {
      p.fail("source", "give either source: (one stream, both eyes side by side) or left: and right: (two streams)");
    }
    std::vector<Source> sources;
    if (two) {
      sources = {read_source(p, "left", settings.api), read_source(p, "right", settings.api)};
    } else {
      sources = {read_source(p, "source", settings.api)};
    }
    fs::path stamps;
    if (p.has("stamps")) {
      if (two) p.fail("stamps", "a stamps file goes with one stream (source:), not with left: and right:");
      stamps = p.require_path("stamps");
    }
    if (p.has("max_pair_gap") && !two) {
      p.fail("max_pair_gap", "a side-by-side stream's two eyes are one frame; max_pair_gap goes with left: and right:");
    }
    // Two devices expose their frames when they will: half a tick apart is too far by
    // default. Files and streams from elsewhere are stamped when read, and a gap between
    // two reads says nothing of the exposures: no limit unless the rig file gives one.
    auto device = [](const Source& s) { return s.index >= 0 || s.target.rfind("/dev/", 0) == 0; };
    const bool devices = two && device(sources[0]) && device(sources[1]);
    if (p.has("max_pair_gap") || devices) {
      max_pair_gap_ns_ = std::llround(p.get_in<double>("max_pair_gap", 0.5 * tick_seconds, 0.0, 10.0, "s") * 1e9);
    }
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
      spec_.baseline_m = p.require<double>("baseline");
    }
    p.finish();
    try {
      spec_.validate();
    } catch (const std::invalid_argument& e) {
      p.fail("", e.what());
    }
    streams_.emplace("camera '" + ctx.name + "'", std::move(sources), settings, stamps, p);
  }

  bool grabbing() const override { return is_active(); }
  void start_grab() override {
    grabbed_once_ = true;
    streams_->start();
  }
  void finish_grab() override { assemble(); }
  std::string timing_json() const override { return streams_->timing().json(); }

 protected:
  void do_configure() override {
    set_spec(spec_);
    const bool one = streams_->sources().size() == 1;
    const cv::Size eye(spec_.width, spec_.height);
    const cv::Size frame = one ? cv::Size(2 * eye.width, eye.height) : eye;  // what each stream must give
    streams_->open(std::vector<cv::Size>(streams_->sources().size(), frame));
    for (std::size_t i = 0; i < streams_->streams().size(); ++i) {
      const cv::Size got = streams_->streams()[i]->reported_size();
      if (got.empty() || got == frame) continue;
      const std::string label = streams_->sources()[i].label;
      streams_->close();
      const std::string expected = calibration_ ? "the calibration " + calibration_file_ + " (image_width, image_height) is for "
                                                : "the rig file's width and height say ";
      params_.fail(calibration_ ? "calibration" : "width",
                   label + " gives " + size_text(got) + " frames; " + expected + size_text(eye) +
                       (one ? " per eye, " + size_text(frame) + " side by side" : ""));
    }
    if (calibration_) maps_ = rectification_maps(*calibration_);
    sequence_ = 0;
    fresh_ = false;
    grabbed_once_ = false;
    pending_ = Status::ok();
  }

  void do_cleanup() override {
    streams_->close();
    maps_.reset();
  }

  Status do_read(StereoFrame& frame) override {
    if (!grabbed_once_) {  // read before the first step: the first frame now
      start_grab();
      assemble();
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
  // The frames of this tick's grabs, as one rectified pair.
  void assemble() {
    std::vector<cv::Mat> raw;
    std::vector<EyeStamp> stamps;
    pending_ = streams_->finish(raw, stamps);
    if (!pending_) return;
    std::int64_t stamp = stamps[0].ns;
    if (raw.size() == 2) {
      const std::int64_t gap = std::abs(stamps[0].ns - stamps[1].ns);
      const bool bad = gap > max_pair_gap_ns_;
      streams_->timing().add_pair_gap(gap, bad);
      if (bad) {
        pending_ = {StatusCode::kNoData, "camera '" + name() + "': the left and right frames are " + ms_text(gap) +
                                             " apart, more than max_pair_gap (" + ms_text(max_pair_gap_ns_) + "): no pair this tick"};
        return;
      }
      stamp = stamps[0].ns + (stamps[1].ns - stamps[0].ns) / 2;  // both eyes' instant: midway
    }
    const int w = spec().width, h = spec().height;
    cv::Mat eyes[2];
    if (raw.size() == 1) {
      const cv::Mat& both = raw[0];
      if (both.cols != 2 * w || both.rows != h) {
        pending_ = {StatusCode::kDeviceError, "camera '" + name() + "': " + streams_->sources()[0].label + " gives " +
                                                  std::to_string(both.cols) + "x" + std::to_string(both.rows) +
                                                  " frames; side by side needs " + std::to_string(2 * w) + "x" +
                                                  std::to_string(h)};
        return;
      }
      eyes[0] = both(cv::Rect(0, 0, w, h));
      eyes[1] = both(cv::Rect(w, 0, w, h));
    } else {
      eyes[0] = raw[0];
      eyes[1] = raw[1];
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
    fresh_ = true;
  }

  // `calibration:` a FileStorage file, or {left, right} ROS camera_info files.
  void read_calibration(const Params& p, cv::Size size) {
    try {
      if (p.node()["calibration"].IsMap()) {
        const Params c = p.section("calibration");
        const fs::path left = c.require_path("left"), right = c.require_path("right");
        c.finish();
        calibration_ = read_ros_camera_info_pair(left, right);
        calibration_file_ = left.filename().string() + " and " + right.filename().string();
      } else {
        const fs::path file = p.require_path("calibration");
        calibration_ = read_opencv_stereo_calibration(file, size);
        calibration_file_ = file.filename().string();
      }
      spec_ = calibration_->rectified();
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      p.fail("calibration", e.what());
    }
  }

  Params params_;
  std::optional<CameraStreams> streams_;
  std::int64_t max_pair_gap_ns_ = std::numeric_limits<std::int64_t>::max();
  StereoSpec spec_;
  std::optional<StereoCalibration> calibration_;
  std::string calibration_file_;
  std::optional<RectificationMaps> maps_;
  StereoFrame frame_;
  Status pending_ = Status::ok();
  std::uint64_t sequence_ = 0;
  bool fresh_ = false, grabbed_once_ = false;
};

}  // namespace

std::unique_ptr<StereoCamera> make_opencv_stereo_camera(const ComponentContext& ctx, double tick_seconds,
                                                        GrabbingCamera*& grabbing) {
  auto c = std::make_unique<OpenCvStereoCamera>(ctx, tick_seconds);
  grabbing = c.get();
  return c;
}

}  // namespace eyehand::rig::camera
