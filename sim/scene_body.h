// A rigid body of the scene beside the robot (physics_world.h): a box on the floor, a
// ball, a mesh, another robot's URDF held rigid. The robot is the multibody; these are
// Bullet rigid bodies in the same world, touching the robot and each other.
#pragma once

#include "model/robot_model.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace eyehand::sim {

struct SceneBody {
  std::string name;                      // for messages ("object 'table'")
  std::vector<model::Collision> shapes;  // in the body frame, whose origin is the centre of mass
  Eigen::Isometry3d world_T_body = Eigen::Isometry3d::Identity();
  double mass = 0.0;         // kg; 0: static, it stays where it is put
  double friction = 0.5;     // Bullet's per-surface coefficient (a contact takes the product of its two surfaces')
  double restitution = 0.0;  // in [0, 1], the same way
  bool collide = true;       // false: nothing touches it (with mass it still falls, through everything)

  // Throws std::invalid_argument naming the body and the field: no shapes, a shape of
  // non-positive size or an unloaded mesh, a negative or non-finite mass, friction or
  // restitution out of range, a pose that is not finite.
  void validate() const;
};

}  // namespace eyehand::sim
