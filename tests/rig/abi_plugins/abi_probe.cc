// The smallest plugin, compiled in ways the program was not (tests/rig/CMakeLists.txt):
// with -mavx2, with -D_GLIBCXX_DEBUG, with clang. Backend EYEHAND_ABI_PROBE_NAME: one joint
// group "arm" of one joint, abi_joint, that reaches every command at once, stamped on the
// host's steady clock. The fingerprint test loads each and expects the loader to refuse it
// by what differs, or to run it when nothing that lays out an object does.
#include "rig/plugin_api.h"

#include <chrono>

namespace {

using namespace eyehand::rig;

class ProbeJointGroup final : public JointGroup {
 public:
  explicit ProbeJointGroup(const ComponentContext& ctx) : JointGroup(ctx.name) {
    start_ = ctx.params.get<double>("start", 0.0);
    ctx.params.finish();
  }

 protected:
  void do_configure() override {
    JointGroupSpec spec;
    spec.joints.push_back({"abi_joint", JointKind::kRevolute, -1.0, 1.0, 2.0, 1.0});
    set_spec(spec);
    position_ = start_;
  }
  Status do_read(JointGroupState& state) override {
    state.position.assign(1, position_);
    state.velocity.assign(1, 0.0);
    state.effort.assign(1, 0.0);
    const auto now = std::chrono::steady_clock::now().time_since_epoch();
    state.stamp = {std::chrono::duration_cast<std::chrono::nanoseconds>(now).count(), ClockDomain::kHostSteady, ++sequence_};
    return Status::ok();
  }
  Status do_write(const std::vector<double>& targets) override {
    position_ = targets.at(0);
    return Status::ok();
  }

 private:
  double start_ = 0.0;
  double position_ = 0.0;
  std::uint64_t sequence_ = 0;
};

class ProbeBackend final : public Backend {
 public:
  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    return std::make_unique<ProbeJointGroup>(ctx);
  }
};

Backend* create(const BackendContext& context) {
  context.params.finish();
  return new ProbeBackend();
}

const EyehandRigPluginV1 kDescriptor{kRigPluginAbiVersion, EYEHAND_ABI_PROBE_NAME, "a plugin built unlike the program",
                                     &create, EYEHAND_RIG_BUILD_FINGERPRINT};

}  // namespace

extern "C" __attribute__((visibility("default"))) const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) {
  return &kDescriptor;
}
