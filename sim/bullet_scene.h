// Internal to eyehand::sim (it includes Bullet, so it is not installed): the collision
// shapes of model geometry, and what the physics world holds beside the robot, the
// floor and the scene's bodies (scene_body.h).
#pragma once

#include "model/robot_model.h"
#include "sim/scene_body.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <memory>
#include <string>
#include <vector>

namespace eyehand::sim {

// One URDF <collision> geometry as a Bullet shape: boxes, cylinders (along z), spheres,
// and meshes as their convex hull (scaled); `margin` on every shape but a sphere's.
// Throws std::runtime_error with `what` ("link 'x': collision 0") for an unloaded mesh.
std::unique_ptr<btCollisionShape> make_collision_shape(const model::Geometry& g, double margin, const std::string& what);

// The lowest world z of a shape at `world_T_shape`, as Bullet's contacts see it (its
// margin included); compounds are searched child by child.
double lowest_z(const btCollisionShape& shape, const btTransform& world_T_shape);

// The floor and the scene's bodies in a Bullet world; it removes them again when
// destroyed, so it must go before the world does.
class BulletScene {
 public:
  BulletScene(btMultiBodyDynamicsWorld& world, double margin) : world_(world), margin_(margin) {}
  ~BulletScene();
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  // The plane z = 0, static. Its bounding box ends kFloorReach above it, so the
  // broadphase pairs only what comes that near (an infinite plane's box would pair it
  // with every link at every step).
  static constexpr double kFloorReach = 0.05;  // m
  void add_floor(double friction, double restitution);
  const btCollisionObject* floor() const { return floor_.get(); }

  // Throws std::invalid_argument for an invalid body (SceneBody::validate).
  int add_body(const SceneBody& body);
  int body_count() const { return static_cast<int>(bodies_.size()); }
  const std::string& body_name(int i) const { return bodies_.at(i).name; }
  btRigidBody& rigid_body(int i) const { return *bodies_.at(i).rigid; }
  bool collides(int i) const { return bodies_.at(i).collide; }
  // Teleports a body, at rest.
  void set_pose(int i, const btTransform& world_T_body);
  // What can touch the robot: the floor (named "the floor") and every colliding body
  // ("object 'NAME'").
  std::vector<std::pair<const btCollisionObject*, std::string>> obstacles() const;

 private:
  struct Body {
    std::string name;
    bool collide = true;
    std::vector<std::unique_ptr<btCollisionShape>> shapes;  // the compound last, when there is one
    std::unique_ptr<btRigidBody> rigid;
  };
  btMultiBodyDynamicsWorld& world_;
  double margin_;
  std::unique_ptr<btCollisionShape> floor_shape_;
  std::unique_ptr<btCollisionObject> floor_;
  std::vector<Body> bodies_;
};

}  // namespace eyehand::sim
