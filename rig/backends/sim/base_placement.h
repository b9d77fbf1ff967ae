// The robot's physics world placed as the rig file's `base:` says (rig/scene_config.h):
// fixed and free bases stand where base.xyz / base.rpy put them; an auto base is raised
// or lowered until its lowest collision point, at the initial posture, is on the floor.
#pragma once

#include "rig/scene_config.h"
#include "sim/physics_world.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace eyehand::rig::simb {

// Builds the world for `robot` at joint positions `q` (over its movable joints). With
// BaseMode::kAuto the world is built twice, the second time from a copy of the model
// whose world_T_root is moved along world z by the first one's lowest point; a robot
// without collision shapes stays where it is, and `notes` says so. Throws what
// PhysicsWorld's constructor throws.
std::unique_ptr<sim::PhysicsWorld> make_placed_world(std::shared_ptr<const model::RobotModel> robot,
                                                     const sim::PhysicsOptions& options, BaseMode mode,
                                                     const Eigen::VectorXd& q, std::vector<std::string>& notes);

}  // namespace eyehand::rig::simb
