// What a backend implements. A rig creates one Backend per backend name it uses
// (all "sim" components share one physics world and renderer, for instance) and
// asks it for each component that names it. Built-in backends and plugins
// implement the same class.
#pragma once

#include "model/attachment.h"
#include "rig/camera.h"
#include "rig/ground_truth.h"
#include "rig/joint_group.h"
#include "rig/params.h"
#include "rig/sim_clock.h"
#include "rig/status.h"
#include "rig/stereo_camera.h"
#include "rig/target_placer.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace eyehand::rig {

enum class ComponentKind { kJointGroup, kStereoCamera, kCamera };
const char* component_kind_name(ComponentKind kind);

struct BackendContext {
  std::string backend_name;        // the name components use in "backend: NAME"
  Params params;                   // the rig's "backends: NAME:" section (empty when absent)
  std::filesystem::path rig_file;  // the rig description ("" when built in code)
  std::filesystem::path model;     // the rig's URDF (RigConfig::model), "" when none
  std::vector<model::Attachment> model_attachments;                 // RigConfig::attachments
  Eigen::Isometry3d model_base = Eigen::Isometry3d::Identity();  // RigConfig::base
  std::vector<std::pair<std::string, Eigen::Isometry3d>> model_fixed_joints;  // RigConfig::fixed_joints
  std::vector<std::pair<std::string, double>> home;                          // RigConfig::home
  std::vector<std::filesystem::path> model_package_path;          // RigConfig::package_path
  std::uint64_t seed = 1;          // derive every random draw from this
  double tick_seconds = 0.040;     // one control tick, s
};

struct ComponentContext {
  std::string name;  // "arm", "head", "gripper", "stereo", ...
  ComponentKind kind = ComponentKind::kJointGroup;
  Params params;     // the component's section; "backend" and "kind" are already read
  std::uint64_t seed = 1;  // the rig seed mixed with the component name
};

class Backend {
 public:
  virtual ~Backend() = default;

  // Create an unconfigured component from its section. Throw ConfigError (through
  // ctx.params) for a bad section; call ctx.params.finish() so unknown keys are caught.
  // The defaults throw ConfigError saying the backend offers no such component.
  virtual std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx);
  virtual std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx);
  virtual std::unique_ptr<Camera> make_camera(const ComponentContext& ctx);

  // One control tick, called by Rig::step() after the protocol has written its
  // commands: a simulated backend advances its time by one tick, a hardware backend
  // waits for its next frame (or returns at once if it has none).
  virtual Status step() { return Status::ok(); }

  // Called by Rig::activate/deactivate after all components have been, for backends
  // that start or stop streaming as a whole.
  virtual void on_rig_activate() {}
  virtual void on_rig_deactivate() {}

  // Sim-only capabilities, nullptr when the backend has none.
  virtual SimClock* clock() { return nullptr; }
  virtual TargetPlacer* target_placer() { return nullptr; }
  virtual GroundTruth* ground_truth() { return nullptr; }

  // Short strings describing the backend for manifests ({"GL_RENDERER": ...}), as a
  // JSON object text; "{}" when there is nothing to say.
  virtual std::string info_json() const { return "{}"; }
};

}  // namespace eyehand::rig
