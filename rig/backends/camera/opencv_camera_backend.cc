#include "rig/backends/camera/opencv_camera_backend.h"

#include "rig/backends/camera/opencv_cameras.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace eyehand::rig {
namespace {

class OpenCvCameraBackend final : public Backend {
 public:
  explicit OpenCvCameraBackend(const BackendContext& ctx) : tick_seconds_(ctx.tick_seconds) { ctx.params.finish(); }

  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    if (!stereo_name_.empty()) {
      ctx.params.fail("backend", "one opencv backend reads one stereo camera; '" + stereo_name_ + "' uses it");
    }
    camera::GrabbingCamera* grabbing = nullptr;
    auto c = camera::make_opencv_stereo_camera(ctx, tick_seconds_, grabbing);
    stereo_name_ = ctx.name;
    cameras_.push_back({ctx.name, grabbing});
    return c;
  }

  std::unique_ptr<Camera> make_camera(const ComponentContext& ctx) override {
    camera::GrabbingCamera* grabbing = nullptr;
    auto c = camera::make_opencv_mono_camera(ctx, grabbing);
    cameras_.push_back({ctx.name, grabbing});
    return c;
  }

  // A tick: every active camera's next frame, all grabbed at once under one deadline each.
  Status step() override {
    for (auto& c : cameras_) {
      if (c.camera->grabbing()) c.camera->start_grab();
    }
    for (auto& c : cameras_) {
      if (c.camera->grabbing()) c.camera->finish_grab();
    }
    return Status::ok();
  }

  // How each camera's frames were stamped and how far apart its pairs were, so far.
  std::string info_json() const override {
    nlohmann::ordered_json j;
    j["backend"] = "opencv";
    for (const auto& c : cameras_) j["cameras"][c.name] = nlohmann::ordered_json::parse(c.camera->timing_json());
    return j.dump();
  }

 private:
  struct Entry {
    std::string name;
    camera::GrabbingCamera* camera;  // owned by the rig, which destroys its components before its backends
  };
  double tick_seconds_;
  std::string stereo_name_;
  std::vector<Entry> cameras_;
};

}  // namespace

std::unique_ptr<Backend> make_opencv_camera_backend(const BackendContext& context) {
  return std::make_unique<OpenCvCameraBackend>(context);
}

}  // namespace eyehand::rig
