// A plugin whose step() stops returning: the mock backend (rig/backends/mock) that, from
// tick `hang_at_tick` on, sleeps `hang_seconds` inside step(), as a driver blocked on a
// device that went silent does. What the rig's step deadline is tested against.
#include "rig/backends/mock/mock_backend.h"
#include "rig/plugin_api.h"

#include <chrono>
#include <thread>

namespace {

using namespace eyehand::rig;

class StuckBackend final : public Backend {
 public:
  explicit StuckBackend(const BackendContext& ctx)
      : hang_at_tick_(ctx.params.get<int>("hang_at_tick", 3)), hang_seconds_(ctx.params.get<double>("hang_seconds", 1e6)),
        mock_(make_mock_backend(ctx)) {}

  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override { return mock_->make_joint_group(ctx); }
  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    return mock_->make_stereo_camera(ctx);
  }
  Status step() override {
    if (ticks_++ >= hang_at_tick_) std::this_thread::sleep_for(std::chrono::duration<double>(hang_seconds_));
    return mock_->step();
  }
  void on_rig_activate() override { mock_->on_rig_activate(); }
  void on_rig_deactivate() override { mock_->on_rig_deactivate(); }
  std::string info_json() const override { return mock_->info_json(); }

 private:
  int hang_at_tick_;
  double hang_seconds_;
  int ticks_ = 0;
  std::unique_ptr<Backend> mock_;
};

Backend* create(const BackendContext& context) { return new StuckBackend(context); }

const EyehandRigPluginV1 kDescriptor{kRigPluginAbiVersion, "stuck", "the mock backend, with a step() that stops returning",
                                     &create, EYEHAND_RIG_BUILD_FINGERPRINT};

}  // namespace

extern "C" __attribute__((visibility("default"))) const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) {
  return &kDescriptor;
}
