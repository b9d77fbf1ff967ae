#include "rig/backends/mock/mock_backend.h"

#include "rig/backends/mock/mock_joint_group.h"
#include "rig/backends/mock/mock_stereo_camera.h"
#include "rig/backends/mock/mock_world.h"

#include <chrono>

namespace eyehand::rig {

namespace {

using mock::MockJointGroup;
using mock::MockStereoCamera;

// The backend is its own simulated clock: Rig::step() and SimClock::step() are the
// same tick.
class MockBackend final : public Backend, public SimClock {
 public:
  explicit MockBackend(const BackendContext& ctx) : tick_seconds_(ctx.tick_seconds), targets_(world_), truth_(world_) {
    world_.options = mock::WorldOptions::read(ctx.params);
    ctx.params.finish();
  }

  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    auto g = std::make_unique<MockJointGroup>(ctx, world_, tick_seconds_);
    groups_.push_back(g.get());
    return g;
  }
  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    return std::make_unique<MockStereoCamera>(ctx, world_);
  }

  Status step() override {
    world_.time_ns += tick_ns();
    world_.host_time_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
    ++world_.ticks;
    for (MockJointGroup* g : groups_) g->advance();
    return Status::ok();
  }
  std::int64_t now_ns() const override { return world_.time_ns; }
  double tick_seconds() const override { return tick_seconds_; }

  SimClock* clock() override { return this; }
  TargetPlacer* target_placer() override { return &targets_; }
  GroundTruth* ground_truth() override { return &truth_; }
  std::string info_json() const override { return "{\"backend\":\"mock\"}"; }

 private:
  std::int64_t tick_ns() const { return seconds_to_ns(tick_seconds_); }

  double tick_seconds_;
  mock::MockWorld world_;
  mock::MockTargetPlacer targets_;
  mock::MockGroundTruth truth_;
  std::vector<MockJointGroup*> groups_;  // owned by the rig; destroyed before this backend
};

}  // namespace

std::unique_ptr<Backend> make_mock_backend(const BackendContext& context) {
  return std::make_unique<MockBackend>(context);
}

}  // namespace eyehand::rig
