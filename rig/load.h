// Opening the rig a command's --rig argument names.
#pragma once

#include "model/composition.h"
#include "rig/rig.h"

#include <filesystem>
#include <memory>
#include <string>

namespace eyehand::rig {

// `rig_arg` is one of
//   - a rig description (.yaml / .yml), e.g. assets/rigs/sim.yaml;
//   - a bare URDF (.urdf): a simulated rig with default settings around it;
//   - a recording folder (holding manifest.json): replays it, every component.
// Returns the rig configured (inactive): call activate() to start. `seed`, when
// given, replaces the description's seed. Throws ConfigError naming file, line and
// key for a bad description, std::runtime_error for a file that cannot be read or a
// backend that cannot start.
std::unique_ptr<Rig> open_rig(const std::string& rig_arg);
std::unique_ptr<Rig> open_rig(const std::string& rig_arg, std::uint64_t seed);

// The description open_rig would use, not yet configured.
RigConfig rig_config_for(const std::string& rig_arg);

// The rig's robot model file (RigConfig::model: the top-level model:, else the sim
// backend's urdf:, resolved against the description's folder; for a recording, the
// model the recorded rig named): what tools that need the robot's model (kinematics,
// info, the viewer, the pointing teacher) read, on simulated, hardware and replayed
// rigs alike. Throws std::runtime_error naming the rig when it names no model.
std::filesystem::path model_urdf(const RigConfig& config);
std::filesystem::path model_urdf(const std::string& rig_arg);
// The default simulated rig around a URDF, all on the sim backend: the shipped rig's
// arm, head and gripper groups that the URDF has (a foreign robot: one group "arm" of
// all its movable joints) and a stereo camera on the URDF's camera_left/right_optical_frame,
// or, without them, `mount: auto` (a pair on the world that sees the whole robot).
// Throws what model::load_urdf throws for a bad URDF.
RigConfig default_sim_rig_config(const std::filesystem::path& urdf);
// What the rig says about its robot: the URDF (model_urdf), the URDFs it attaches, the
// base pose, the fixed joints it moves and its package_path. Throws what model_urdf throws.
model::ModelAssembly model_assembly(const RigConfig& config);
// The rig's robot: model::load_model of model_assembly; `with_meshes` false reads the
// meshes' paths only (kinematics needs no triangles). Throws what model_urdf and
// model::load_model throw.
model::RobotModel load_model(const RigConfig& config, bool with_meshes = true);

// A rig description that replays `recording_dir` with every component it recorded.
RigConfig replay_rig_config(const std::filesystem::path& recording_dir);

}  // namespace eyehand::rig
