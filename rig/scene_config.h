// The world around the robot, as the rig file's top-level `scene:` and `base:` describe
// it: the floor, the objects beside the robot, and how the robot's root link holds. The
// simulator builds them (rig/backends/sim/); a viewer reads the objects' shapes here and
// their poses from the simulator's ground truth (GroundTruth::link_pose(object name)).
//
//   base: auto                           # or fixed (the default) | free; or {mode: auto, xyz: .., rpy: ..}
//   scene:
//     floor: {collide: true, friction: 1.0, restitution: 0.0}
//     objects:                           # a map from name to object
//       table: {box: [1.0, 0.8, 0.7], xyz: [0.6, 0, 0.35]}                 # static (mass 0)
//       ball:  {sphere: 0.05, xyz: [0.6, 0, 1.0], mass: 0.2, rgba: [1, 0.4, 0, 1]}
//       can:   {cylinder: [0.03, 0.12], xyz: [..], rpy: [..], mass: 0.3}    # [radius, length], along z
//       duck:  {mesh: duck.obj, scale: [0.1, 0.1, 0.1], xyz: [..]}         # drawn in its own colours
//       crate: {box: [0.4, 0.4, 0.4], texture: crate.png, xyz: [..]}     # the image on every face
//       cart:  {urdf: cart.urdf, xyz: [..]}                                # held rigid at its zero posture
#pragma once

#include "rig/params.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::rig {

// How the robot's root link holds (the top-level `base:`).
enum class BaseMode {
  kFixed,  // welded to the world at base.xyz / base.rpy
  kFree,   // a free body starting there, simulated (it stands, falls or is pushed)
  kAuto,   // welded, with its height chosen so that its lowest collision point at the
           // simulator's initial posture is on the floor: a bare humanoid stands on its feet
};
const char* base_mode_name(BaseMode mode);  // "fixed", "free", "auto"

struct SceneFloor {
  bool collide = true;       // false: drawn only, as before the floor held
  double friction = 1.0;     // Bullet's per-surface coefficient, in [0, 10]
  double restitution = 0.0;  // in [0, 1]
};

struct SceneObject {
  enum class Shape { kBox, kSphere, kCylinder, kMesh, kUrdf };
  std::string name;  // its key; the ground truth's name for its pose
  Shape shape = Shape::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // box: full edges, m
  double radius = 0.0;                                 // sphere, cylinder: m
  double length = 0.0;                                 // cylinder, along its z axis: m
  std::filesystem::path file;                          // mesh or URDF, resolved against the rig file
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();     // mesh
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();  // xyz, rpy (its origin is its centre of mass)
  double mass = 0.0;                                   // kg; 0: static
  std::optional<Eigen::Vector4d> rgba;                 // none: grey, or a mesh's or URDF's own colours
  std::filesystem::path texture;                       // box: an image on each face (upright on the sides); "" none
  double friction = 0.5;
  double restitution = 0.0;
  bool collide = true;  // false: drawn and in the ground truth, touching nothing
  int line = 0;         // where it is in the rig file, for messages
};
const char* shape_name(SceneObject::Shape shape);  // "box", "sphere", ...

struct SceneConfig {
  SceneFloor floor;
  std::vector<SceneObject> objects;  // in file order
};

// Reads `scene:` (an empty section gives the defaults). Throws ConfigError naming the
// key: no shape or two, a size that is not positive, a mesh or URDF file that does not
// exist, a mass, friction or restitution out of range, an unknown key.
SceneConfig read_scene_config(const Params& scene);

}  // namespace eyehand::rig
