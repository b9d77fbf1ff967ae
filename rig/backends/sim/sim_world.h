// What the sim backend's components share: the model, the physics world and its
// position servo, the renderer (made when a camera asks for one), the tick counter and per-tick caches.
#pragma once

#include "rig/backends/sim/camera_mount.h"
#include "rig/backends/sim/scene_objects.h"
#include "rig/joint_group.h"
#include "rig/stamp.h"
#include "rig/status.h"

#include "model/kinematics.h"
#include "model/robot_model.h"
#include "sim/physics_world.h"
#include "sim/position_servo.h"
#include "sim/render/renderer.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace eyehand::rig::simb {

struct SimShared {
  std::unique_ptr<sim::PhysicsWorld> world;  // owns the model with everything else built from it
  std::unique_ptr<sim::PositionServo> servo;
  std::unique_ptr<render::Renderer> renderer;
  render::RenderOptions render_options;
  std::vector<int> movable;                // model joint index of each entry of q
  Eigen::VectorXd targets;                 // position targets over `movable`
  std::uint64_t ticks = 0;
  std::int64_t tick_ns = 40'000'000;

  double target_radius = 0.012;
  Eigen::Vector4d target_rgba{0.1, 0.2, 1.0, 1.0};
  std::optional<Eigen::Vector3d> target;
  std::uint64_t scene_version = 0;  // bumped when the target moves: cached frames are redrawn
  std::vector<SceneObject> objects;        // the rig file's scene objects (rig/scene_config.h)
  std::vector<int> object_bodies;          // the physics body of each
  std::optional<SceneRenderModel> render_scene;  // the robot and the objects' parts; none without objects
  int target_body = -1;                    // the target ball's physics body; -1: a marker only
  // Where a hidden target's body waits: far below the floor, where nothing comes.
  static inline const Eigen::Vector3d kTargetParking{0.0, 0.0, -1000.0};
  std::optional<StereoMount> camera;    // set by the stereo component, for the ground truth
  std::vector<std::pair<std::string, MonoMount>> mono_cameras;  // component name and mount of each mono camera
  // Hardware in the loop (joint_playback.h): the indices into q this backend's groups drive,
  // and the joints another backend drives with their measured positions, which
  // link_poses() shows (through `kinematics`).
  std::vector<int> claimed;
  std::vector<std::pair<int, double>> shown;
  std::shared_ptr<const model::Kinematics> kinematics;
  // Velocity and effort commands per joint of q (command_modes.h): the mode its group last
  // commanded (position unless told otherwise) and the value (rad/s or N m).
  struct CommandModes {
    std::vector<ControlMode> mode;
    Eigen::VectorXd value;
    void resize(std::size_t joints);
    bool any(ControlMode m) const;
  } command_modes;

  // When a camera's cached frame was drawn: it is redrawn once the tick or the scene
  // (the target) changed.
  struct FrameAge {
    std::uint64_t tick = ~0ull;
    std::uint64_t scene = 0;
  };
  FrameAge frame_age() const { return {ticks, scene_version}; }
  bool is_current(const FrameAge& drawn) const { return drawn.tick == ticks && drawn.scene == scene_version; }
  // The stamp of a frame drawn now.
  SampleStamp frame_stamp() const {
    SampleStamp stamp;
    stamp.time_ns = now_ns();
    stamp.domain = ClockDomain::kSimulation;
    stamp.sequence = ticks;
    return stamp;
  }

  const model::RobotModel& model() const { return world->model(); }
  std::int64_t now_ns() const { return static_cast<std::int64_t>(ticks) * tick_ns; }
  // Joint state and link poses of the current tick (computed once per tick).
  const sim::JointState& joint_state();
  const std::vector<Eigen::Isometry3d>& link_poses();
  // The renderer's poses of this tick and scene: link_poses(), then the objects' parts.
  const std::vector<Eigen::Isometry3d>& render_poses();
  void invalidate() { state_tick_ = poses_tick_ = ~0ull; render_age_ = {}; }
  render::Renderer& renderer_or_make();

 private:
  sim::JointState state_;
  std::vector<Eigen::Isometry3d> poses_;
  std::uint64_t state_tick_ = ~0ull, poses_tick_ = ~0ull;
  std::vector<Eigen::Isometry3d> render_poses_, object_poses_;
  FrameAge render_age_;
};

}  // namespace eyehand::rig::simb
