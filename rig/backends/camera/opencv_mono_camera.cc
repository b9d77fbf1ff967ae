// The opencv mono camera (kind camera): one stream, undistorted when it has a calibration.
#include "rig/backends/camera/camera_streams.h"
#include "rig/backends/camera/opencv_cameras.h"
#include "rig/backends/camera/stereo_calibration.h"

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::rig::camera {
namespace {

class OpenCvMonoCamera final : public Camera, public GrabbingCamera {
 public:
  explicit OpenCvMonoCamera(const ComponentContext& ctx) : Camera(ctx.name), params_(ctx.params) {
    const Params& p = ctx.params;
    const CaptureSettings settings = read_capture_settings(p);
    std::vector<Source> sources = {read_source(p, "source", settings.api)};
    const std::filesystem::path stamps = p.has("stamps") ? p.require_path("stamps") : std::filesystem::path();
    const int width = p.get_in<int>("width", 0, 0, kMaxImageSide, "px");
    const int height = p.get_in<int>("height", 0, 0, kMaxImageSide, "px");
    if (p.has("calibration")) {
      try {
        calibration_ = read_mono_calibration(p.require_path("calibration"));
        spec_ = calibration_->undistorted();
      } catch (const ConfigError&) {
        throw;
      } catch (const std::exception& e) {
        p.fail("calibration", e.what());
      }
      for (const char* key : {"fx", "fy", "cx", "cy"}) {
        if (p.has(key)) p.fail(key, "given beside a calibration: the undistorted intrinsics are the calibration's");
      }
      if ((width && width != spec_.width) || (height && height != spec_.height)) {
        p.fail("width", "the calibration is for " + std::to_string(spec_.width) + "x" + std::to_string(spec_.height) +
                            " images, the rig file says " + std::to_string(width) + "x" + std::to_string(height));
      }
    } else {
      if (!width || !height) p.fail(width ? "height" : "width", "missing: the image size, px");
      spec_.width = width;
      spec_.height = height;
      spec_.fx = p.require<double>("fx");
      spec_.fy = p.get<double>("fy", spec_.fx);
      spec_.cx = p.get<double>("cx", 0.5 * (width - 1));
      spec_.cy = p.get<double>("cy", 0.5 * (height - 1));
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
    const cv::Size size(spec_.width, spec_.height);
    streams_->open({size});
    const cv::Size got = streams_->streams()[0]->reported_size();
    if (!got.empty() && got != size) {
      const std::string label = streams_->sources()[0].label;
      streams_->close();
      params_.fail(calibration_ ? "calibration" : "width",
                   label + " gives " + std::to_string(got.width) + "x" + std::to_string(got.height) + " frames; " +
                       (calibration_ ? "the calibration (image_width, image_height) is for " : "the rig file says ") +
                       std::to_string(size.width) + "x" + std::to_string(size.height));
    }
    if (calibration_) maps_ = undistortion_maps(*calibration_);
    sequence_ = 0;
    fresh_ = false;
    grabbed_once_ = false;
    pending_ = Status::ok();
  }

  void do_cleanup() override {
    streams_->close();
    maps_.reset();
  }

  Status do_read(CameraFrame& frame) override {
    if (!grabbed_once_) {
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
  void assemble() {
    std::vector<cv::Mat> raw;
    std::vector<EyeStamp> stamps;
    pending_ = streams_->finish(raw, stamps);
    if (!pending_) return;
    if (raw[0].cols != spec().width || raw[0].rows != spec().height) {
      pending_ = {StatusCode::kDeviceError, "camera '" + name() + "': " + streams_->sources()[0].label + " gives " +
                                                std::to_string(raw[0].cols) + "x" + std::to_string(raw[0].rows) +
                                                " frames, the spec " + std::to_string(spec().width) + "x" +
                                                std::to_string(spec().height)};
      return;
    }
    if (maps_) {
      cv::remap(raw[0], frame_.image, maps_->left_x, maps_->left_y, cv::INTER_LINEAR);
    } else {
      raw[0].copyTo(frame_.image);
    }
    frame_.stamp.time_ns = stamps[0].ns;
    frame_.stamp.domain = ClockDomain::kHostSteady;
    frame_.stamp.sequence = ++sequence_;
    fresh_ = true;
  }

  Params params_;
  std::optional<CameraStreams> streams_;
  CameraSpec spec_;
  std::optional<MonoCalibration> calibration_;
  std::optional<RectificationMaps> maps_;
  CameraFrame frame_;
  Status pending_ = Status::ok();
  std::uint64_t sequence_ = 0;
  bool fresh_ = false, grabbed_once_ = false;
};

}  // namespace

std::unique_ptr<Camera> make_opencv_mono_camera(const ComponentContext& ctx, GrabbingCamera*& grabbing) {
  auto c = std::make_unique<OpenCvMonoCamera>(ctx);
  grabbing = c.get();
  return c;
}

}  // namespace eyehand::rig::camera
