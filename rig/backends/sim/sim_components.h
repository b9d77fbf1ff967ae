// The sim backend's joint group, stereo camera and mono camera.
#pragma once

#include "rig/backend.h"
#include "rig/backends/sim/sim_world.h"

#include "sim/render/camera.h"

namespace eyehand::rig::simb {

// The intrinsics keys of a camera section (both kinds): a 640-pixel image has the
// experiments' 686.2 px focal length, scaled with the width. Throws ConfigError naming
// the key.
render::PinholeCamera read_pinhole(const Params& p);

class SimJointGroup : public JointGroup {
 public:
  // Reads "joints" (defaults for arm, head, gripper). Throws ConfigError naming a
  // joint the URDF does not have or that is fixed.
  SimJointGroup(const ComponentContext& ctx, SimShared& shared);

 protected:
  void do_configure() override { set_spec(spec_); }
  Status do_read(JointGroupState& state) override;
  Status do_write(const std::vector<double>& targets) override;
  Status do_write_velocity(const std::vector<double>& velocities) override;
  Status do_write_effort(const std::vector<double>& efforts) override;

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
  bool supports_regions() const override { return true; }  // scissored rendering

 private:
  const StereoMount& mount() const { return *shared_.camera; }

  SimShared& shared_;
  Params params_;  // for messages naming the section's keys
  render::PinholeCamera camera_;
  StereoSpec spec_;
  StereoFrame frame_;
  SimShared::FrameAge drawn_;
  render::StereoRegions drawn_regions_;  // what frame_ holds (clipped; empty: whole)
};

// A mono camera: one eye rendered at its mount (MonoMount) with the stereo camera's
// intrinsics keys.
class SimCamera : public Camera {
 public:
  // Reads the mount (frame: or mount:), width, height, fx, fy, cx, cy, near, far. Throws
  // ConfigError for a link the URDF lacks or invalid intrinsics.
  SimCamera(const ComponentContext& ctx, SimShared& shared);

 protected:
  void do_configure() override;
  void do_cleanup() override { frame_ = CameraFrame{}; }
  Status do_read(CameraFrame& frame) override;

 private:
  SimShared& shared_;
  MonoMount mount_;
  std::uint32_t noise_camera_;  // the renderer's noise streams: 0 is the stereo camera's
  render::PinholeCamera camera_;
  CameraFrame frame_;
  SimShared::FrameAge drawn_;
};

}  // namespace eyehand::rig::simb
