// A rig description: one YAML file (schema in assets/rigs/sim.yaml and README.md).
//
//   name: sim                 # free text
//   seed: 1                   # every random draw of every backend derives from it
//   tick: 0.040               # control tick, s
//   stale_tolerance: 0.020    # max |joint stamp - frame stamp| in one observation, s
//   plugin_path: [dir, ...]   # searched for backend plugins before EYEHAND_PLUGIN_PATH
//   record: DIR               # optional: record every observation into DIR
//   model: robot.urdf         # the robot (else backends: sim: urdf:)
//   package_path: [dir, ...]  # package:// roots, searched before the URDF's folders
//   base: {xyz: [..], rpy: [..]}  # optional: where the robot's root link is in the world
//   attach: {head: {model: head.urdf, parent: world, xyz: [..], rpy: [..]}}  # more URDFs, one model
//   scene: {floor: {...}, objects: {...}}  # the floor and the objects beside the robot (scene_config.h)
//   backends:                 # optional per-backend shared settings
//     sim: {urdf: ../urdf/eyehand_rig.urdf, ...}
//   components:               # each names its backend; kind from the name or "kind:"
//     arm:     {backend: sim, ...}
//     head:    {backend: sim, ...}
//     gripper: {backend: sim, ...}
//     stereo:  {backend: sim, ...}
#pragma once

#include "model/attachment.h"
#include "model/robot_model.h"
#include "rig/backend.h"
#include "rig/experiment_roles.h"
#include "rig/params.h"
#include "rig/scene_config.h"
#include "rig/seed.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::rig {

struct ComponentConfig {
  std::string name;
  ComponentKind kind = ComponentKind::kJointGroup;
  std::string backend;
  int backend_line = 0;  // where "backend:" is, for messages
  Params params;         // the whole section; "backend" and "kind" are marked read
};

// Bounds checked at parse time: a tick of more than 10 s is no control loop, one under a
// microsecond makes every nanosecond stamp the same few values, and a tolerance of an
// hour already accepts any pairing a rig can produce.
inline constexpr double kMinTickSeconds = 1e-6;
inline constexpr double kMaxTickSeconds = 10.0;
inline constexpr double kMaxStaleToleranceSeconds = 3600.0;

struct RigConfig {
  std::string source;                 // file label used in messages ("" when built in code)
  std::filesystem::path base_dir;     // relative paths resolve against it
  std::string text;                   // the YAML text it was parsed from (recorded, hashed)
  std::string name = "rig";
  std::uint64_t seed = 1;
  double tick_seconds = 0.040;        // s
  double stale_tolerance = 0.020;     // s
  std::vector<std::filesystem::path> plugin_path;
  std::filesystem::path record_dir;   // empty: no recording
  // The robot's URDF, whatever drives it: the top-level `model:`, else the sim
  // backend's `urdf:`; empty when the rig names neither (a mock rig).
  std::filesystem::path model;
  // Further URDFs composed into the model, in file order (model/composition.h):
  //   attach: {NAME: {model: head.urdf, parent: world | LINK, xyz: [x, y, z], rpy: [r, p, y]}}
  // each URDF's root link fixed at that pose (m, rad) in the parent's frame, the world or a
  // link of the model or of an earlier attachment; URDF paths relative to the rig file.
  std::vector<model::Attachment> attachments;
  // Roots for the model's package://NAME/... meshes (NAME is a folder in one of them),
  // searched before the URDF's ancestors and EYEHAND_PACKAGE_PATH; relative to the rig file.
  std::vector<std::filesystem::path> package_path;
  // Where the model's root link is in the world: the top-level
  //   base: {xyz: [x, y, z], rpy: [roll, pitch, yaw]}   (m, rad; URDF convention)
  // identity when absent.
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  // How the root link holds there (scene_config.h): `base: fixed | free | auto` alone, or
  // `mode:` beside xyz and rpy. With auto, the simulator chooses the height (Rig::configure
  // sets `base` to its choice).
  BaseMode base_mode = BaseMode::kFixed;
  // The floor and the objects beside the robot (scene_config.h).
  SceneConfig scene;
  // Fixed joints of the model placed elsewhere than the URDF puts them, e.g. a camera head
  // moved without editing the robot's URDF:
  //   fixed_joints: {head_post_joint: {xyz: [x, y, z], rpy: [roll, pitch, yaw]}}
  // (the child frame in the parent link's frame, m, rad). Every loader of the rig's model
  // applies them.
  model::FixedJointOrigins fixed_joints;
  // The posture the hand-eye experiments hold the joints they do not move at, and where
  // the simulated rig starts: joint name -> rad (m for prismatic), replacing the shipped
  // rig's home (model/home_posture.h) joint by joint.
  //   home: {arm_joint_5: 0.0}
  std::vector<std::pair<std::string, double>> home;
  // Where the pointing experiment shows its balls on this rig: an axis-aligned box in the
  // world (m), out of the arm's reach and in view of both cameras from one fixation of its
  // centre; the experiment's own box (tools/protocols/pointing_geometry.h) when absent.
  //   pointing_cube: {lo: [x, y, z], hi: [x, y, z]}
  struct Box {
    Eigen::Vector3d lo, hi;
  };
  std::optional<Box> pointing_cube;
  // Which joints, links and markers the experiments use (rig/experiment_roles.h); none:
  // eyehand's own robot's.
  //   experiments: {arm: {...}, gaze: {...}, hand_marker: {...}, pointing: {...}}
  std::optional<ExperimentRoles> experiments;
  std::map<std::string, Params> backends;
  std::vector<ComponentConfig> components;  // in file order
  Params root;

  // Throws std::invalid_argument naming the field and value.
  void validate() const;
  const ComponentConfig* find(const std::string& component) const;
  // The rig file's roles, else the built-in roles of eyehand's own robot.
  ExperimentRoles experiment_roles() const { return experiments ? *experiments : shipped_experiment_roles(); }
};

// Parses a rig description. Throws ConfigError naming file, line and key for
// malformed YAML, a missing or mistyped field, or an unknown key. Unknown backend
// names are caught when the rig is configured (plugins are found then).
RigConfig parse_rig_config(const std::string& yaml_text, const std::string& label,
                           const std::filesystem::path& base_dir);
// Reads and parses a file. Throws ConfigError (std::runtime_error) when unreadable.
RigConfig load_rig_config(const std::filesystem::path& file);
// A YAML document as text (block style, doubles with 17 significant digits), for
// rig descriptions made in code: quoting is the emitter's job, never ours.
std::string emit_yaml(const YAML::Node& doc);

}  // namespace eyehand::rig
