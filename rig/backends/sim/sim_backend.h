// The sim backend: the Bullet physics world (sim/physics_world.h) and the EGL
// renderer (sim/render/renderer.h) in lockstep. One step() is one control tick of
// physics; a frame is rendered only when the camera is read, at most once per tick,
// from the physics link poses of that tick. Provides the simulated clock, the target
// placer (the blue LED as an emissive marker) and ground truth (physics link poses).
//
//   backends:
//     sim:
//       urdf: ../urdf/eyehand_rig.urdf      # required
//       physics: {substeps: 10, time_step: 0.004, control_frequency_hz: 6,
//                 control_damping_ratio: 1, gravity_compensation: true, gravity: -9.81,
//                 limit_velocity: true, solver_iterations: 10,   # time_step*substeps = tick
//                 self_collision: adjacent_excluded}   # none | base | adjacent_excluded | all
//       render: {noise_stddev: 0, msaa_samples: 0, ground: true}
//       target: {radius: 0.012, rgba: [0.1, 0.2, 1, 1]}
//       initial: {arm_joint_2: -0.1, ...}   # rad / m; defaults to the experiment home
//   components:
//     arm: {backend: sim, joints: [...]}    # joints default to our rig's groups
//     stereo: {backend: sim, left_frame: camera_left_optical_frame,
//              right_frame: camera_right_optical_frame, width: 640, height: 480,
//              fx: 686.2, fy: 686.2, cx: 319.5, cy: 239.5, near: 0.05, far: 10}
//       or, for a camera the URDF does not have (camera_mount.h):
//              mount: {link: world, xyz: [1.5, 0, 1.2], look_at: [0, 0, 0.5]}, baseline: 0.12
//
// The physics world's warnings (efforts of 0, shapes overlapping at the initial pose)
// go to stderr once, naming the URDF, and into info_json() as physics_warnings.
#pragma once

#include "model/robot_model.h"
#include "rig/backend.h"
#include "rig/backend_registry.h"
#include "rig/camera.h"
#include "rig/rig_config.h"

#include <memory>
#include <string>
#include <vector>

namespace eyehand::rig {

// A camera of the sim backend as it would publish it, read from the rig description and
// the robot model alone: no physics world and no renderer are built, so a robot of
// thousands of links is described in the time its URDF takes to read. What `eyehand
// info` lists.
struct SimCameraDescription {
  std::string component;
  bool stereo = false;
  CameraSpec eye;          // one eye's intrinsics (px)
  double baseline = 0.0;   // m, stereo pairs only
  std::string mount;       // "URDF links A, B", "on link L", "on the world", ...
  std::string left_frame, right_frame;  // stereo pairs
  std::string frame;                    // mono cameras
};
// Every camera component on backend sim, in rig order, with the link poses of the
// model's home posture (mount: auto is placed from them). Throws ConfigError naming the
// key, as configuring the backend would.
std::vector<SimCameraDescription> describe_sim_cameras(const RigConfig& config,
                                                       const std::shared_ptr<const model::RobotModel>& model);

// Loads the URDF and builds the physics world. Throws ConfigError for a bad section
// (naming file, line, key), std::runtime_error for a URDF the simulator cannot take.
std::unique_ptr<Backend> make_sim_backend(const BackendContext& context);

}  // namespace eyehand::rig
