// The rig file's scene objects (rig/scene_config.h) as the simulator and a viewer need
// them: collision shapes for the physics body, visuals for the renderer, both in the
// object's frame; and the renderer's model of the whole scene, the robot's links followed
// by one link per drawn part of each object.
#pragma once

#include "rig/scene_config.h"
#include "model/robot_model.h"
#include "sim/scene_body.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::rig::simb {

// One drawn part of an object: a box, sphere, cylinder or mesh is one part; a URDF object
// has a part per link with visuals, at its zero posture (joints clamped into their limits).
struct ObjectPart {
  Eigen::Isometry3d object_T_part = Eigen::Isometry3d::Identity();
  std::vector<model::Visual> visuals;  // in the part's frame
};

struct ObjectGeometry {
  std::vector<model::Collision> collisions;  // in the object's frame
  std::vector<ObjectPart> parts;
};

// Loads what an object is made of (a mesh, a URDF and its meshes, found through
// `package_roots` as the robot's are). Throws ConfigError naming the rig file, the
// object's line and key when its file cannot be loaded.
ObjectGeometry object_geometry(const SceneObject& object, const std::vector<std::filesystem::path>& package_roots,
                               const std::string& rig_file);

// The object as a physics body: its collision shapes, pose, mass, surface and collide flag.
sim::SceneBody scene_body(const SceneObject& object, const ObjectGeometry& geometry);

// Every object's geometry, in the scene's order.
std::vector<ObjectGeometry> scene_geometry(const SceneConfig& scene, const std::vector<std::filesystem::path>& package_roots,
                                           const std::string& rig_file);

// What the renderer draws: the robot's links (same indices) and then each object's parts.
struct SceneRenderModel {
  model::RobotModel model;
  struct Extra {
    int object = -1;
    Eigen::Isometry3d object_T_part = Eigen::Isometry3d::Identity();
  };
  std::vector<Extra> extras;  // one per link after the robot's
  // The world pose of every link of `model`: the robot's as given, each part from its
  // object's world pose.
  void poses(const std::vector<Eigen::Isometry3d>& robot_links, const std::vector<Eigen::Isometry3d>& world_T_objects,
             std::vector<Eigen::Isometry3d>& out) const;
};
SceneRenderModel scene_render_model(const model::RobotModel& robot, const std::vector<ObjectGeometry>& objects);

// Throws ConfigError at the object when its name is a link of the robot (the ground
// truth answers for both by name) or a name the simulator keeps for itself.
void check_object_names(const SceneConfig& scene, const model::RobotModel& robot, const std::string& rig_file);

}  // namespace eyehand::rig::simb
