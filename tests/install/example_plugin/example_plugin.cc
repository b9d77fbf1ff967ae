// The smallest useful backend plugin: backend "example_hold", whose joint groups reach
// every position command at once (an ideal position-controlled device), each sample
// stamped on the rig's clock (BackendContext::clock) so that it pairs with the rig's
// frames, simulated or not. Parameters: `joints: [name, ...]` with limits of +-pi.
// `eyehand contract --rig FILE --no-camera` checks it.
#include "rig/plugin_api.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace eyehand::rig;

class HoldJointGroup : public JointGroup {
 public:
  HoldJointGroup(const ComponentContext& ctx, const RigClock* clock) : JointGroup(ctx.name), clock_(clock) {
    names_ = ctx.params.require<std::vector<std::string>>("joints");
    ctx.params.finish();
  }

 protected:
  void do_configure() override {
    JointGroupSpec spec;
    for (const auto& n : names_) spec.joints.push_back({n, JointKind::kRevolute, -M_PI, M_PI, 1.0, 1.0});
    set_spec(spec);
    position_.assign(names_.size(), 0.0);
  }
  Status do_read(JointGroupState& state) override {
    state.position = position_;
    state.velocity.assign(position_.size(), 0.0);
    state.effort.assign(position_.size(), 0.0);
    state.stamp = clock_->now();  // the instant of the rig's tick, on the rig's clock
    state.stamp.sequence = ++sequence_;
    return Status::ok();
  }
  Status do_write(const std::vector<double>& targets) override {
    position_ = targets;
    return Status::ok();
  }

 private:
  const RigClock* clock_;
  std::vector<std::string> names_;
  std::vector<double> position_;
  std::uint64_t sequence_ = 0;
};

class HoldBackend : public Backend {
 public:
  explicit HoldBackend(const BackendContext& ctx) : clock_(ctx.clock) {
    if (!clock_) throw std::invalid_argument("example_hold: made outside a rig (no rig clock)");
  }
  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    return std::make_unique<HoldJointGroup>(ctx, clock_);
  }

 private:
  const RigClock* clock_;
};

Backend* create(const BackendContext& context) { return new HoldBackend(context); }

const EyehandRigPluginV1 kDescriptor{kRigPluginAbiVersion, "example_hold",
                                     "out-of-tree example: joints that reach every command at once", &create,
                                     EYEHAND_RIG_BUILD_FINGERPRINT};

}  // namespace

extern "C" __attribute__((visibility("default"))) const EyehandRigPluginV1* eyehand_rig_plugin_v1(void) {
  return &kDescriptor;
}
