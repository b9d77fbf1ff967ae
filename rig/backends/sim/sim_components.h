// The sim backend's joint group and stereo camera.
#pragma once

#include "rig/backend.h"
#include "rig/backends/sim/sim_world.h"

#include "sim/render/camera.h"

namespace eyehand::rig::simb {

class SimJointGroup : public JointGroup {
 public:
  // Reads "joints" (defaults for arm, head, gripper). Throws ConfigError naming a
  // joint the URDF does not have or that is fixed.
  SimJointGroup(const ComponentContext& ctx, SimShared& shared);

 protected:
  void do_configure() override { set_spec(spec_); }
  Status do_read(JointGroupState& state) override;
  Status do_write(const std::vector<double>& targets) override;

 private:
  SimShared& shared_;
  JointGroupSpec spec_;
  std::vector<int> q_index_;  // index into the physics joint vector per joint
};

class SimStereoCamera : public StereoCamera {
 public:
  // Reads the mount (camera_mount.h), width, height, fx, fy, cx, cy, near, far. Throws
  // ConfigError for a frame or link the URDF lacks or invalid intrinsics.
  SimStereoCamera(const ComponentContext& ctx, SimShared& shared);

 protected:
  void do_configure() override;
  void do_cleanup() override { frame_ = StereoFrame{}; }
  Status do_read(StereoFrame& frame) override;

 private:
  const StereoMount& mount() const { return *shared_.camera; }

  SimShared& shared_;
  render::PinholeCamera camera_;
  StereoSpec spec_;
  StereoFrame frame_;
  std::uint64_t frame_tick_ = ~0ull;
  std::uint64_t frame_scene_ = 0;
};

}  // namespace eyehand::rig::simb
