#include "sim/bullet_scene.h"

#include "model/core/field_check.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace eyehand::sim {
namespace {

btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

btTransform to_bt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())),
                     to_bt(Eigen::Vector3d(t.translation())));
}

// The plane z = 0 whose bounding box stops BulletScene::kFloorReach above it.
ATTRIBUTE_ALIGNED16(class) FloorShape : public btStaticPlaneShape {
 public:
  BT_DECLARE_ALIGNED_ALLOCATOR();
  FloorShape() : btStaticPlaneShape(btVector3(0, 0, 1), 0) {}
  void getAabb(const btTransform& t, btVector3& lo, btVector3& hi) const override {
    (void)t;
    lo.setValue(-BT_LARGE_FLOAT, -BT_LARGE_FLOAT, -BT_LARGE_FLOAT);
    hi.setValue(BT_LARGE_FLOAT, BT_LARGE_FLOAT, btScalar(BulletScene::kFloorReach));
  }
};

}  // namespace

std::unique_ptr<btCollisionShape> make_collision_shape(const model::Geometry& g, double margin, const std::string& what) {
  std::unique_ptr<btCollisionShape> shape;
  switch (g.kind) {
    case model::Geometry::Kind::kBox: shape = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(g.box_size / 2))); break;
    case model::Geometry::Kind::kCylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(btScalar(g.radius), btScalar(g.radius), btScalar(g.length / 2)));
      break;
    case model::Geometry::Kind::kSphere: shape = std::make_unique<btSphereShape>(btScalar(g.radius)); break;
    case model::Geometry::Kind::kMesh: {
      if (!g.mesh) throw std::runtime_error(what + ": mesh not loaded (ModelLoadOptions::load_meshes)");
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Eigen::Vector3f& p : g.mesh->positions) {
        hull->addPoint(to_bt(Eigen::Vector3d(p.cast<double>().cwiseProduct(g.mesh_scale))), false);
      }
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      shape = std::move(hull);
      break;
    }
  }
  if (g.kind != model::Geometry::Kind::kSphere) shape->setMargin(btScalar(margin));
  return shape;
}

double lowest_z(const btCollisionShape& shape, const btTransform& world_T_shape) {
  if (shape.isCompound()) {
    const auto& compound = static_cast<const btCompoundShape&>(shape);
    double lowest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < compound.getNumChildShapes(); ++i) {
      lowest = std::min(lowest, lowest_z(*compound.getChildShape(i), world_T_shape * compound.getChildTransform(i)));
    }
    return lowest;
  }
  if (!shape.isConvex()) return -std::numeric_limits<double>::infinity();  // none of ours; never "above" anything
  // The support point along world -z, found in the shape's frame.
  const btVector3 down = world_T_shape.getBasis().transpose() * btVector3(0, 0, -1);
  const btVector3 p = static_cast<const btConvexShape&>(shape).localGetSupportingVertex(down);
  return (world_T_shape * p).z();
}

void SceneBody::validate() const {
  const std::string who = "scene body '" + name + "'";
  if (shapes.empty()) throw std::invalid_argument(who + ": has no shape");
  const FieldCheck require(who);
  require(std::isfinite(mass) && mass >= 0, "mass", mass, "must be >= 0 kg (0: static)");
  require(std::isfinite(friction) && friction >= 0 && friction <= 10, "friction", friction, "must be in [0, 10]");
  require(std::isfinite(restitution) && restitution >= 0 && restitution <= 1, "restitution", restitution, "must be in [0, 1]");
  if (!world_T_body.matrix().allFinite()) throw std::invalid_argument(who + ": its pose is not finite");
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const model::Geometry& g = shapes[i].geometry;
    const std::string shape = "shape " + std::to_string(i);
    switch (g.kind) {
      case model::Geometry::Kind::kBox:
        if (!(g.box_size.minCoeff() > 0) || !g.box_size.allFinite()) throw std::invalid_argument(who + ": " + shape + ": a box needs three sizes > 0 m");
        break;
      case model::Geometry::Kind::kCylinder:
        if (!(g.radius > 0 && g.length > 0 && std::isfinite(g.radius) && std::isfinite(g.length)))
          throw std::invalid_argument(who + ": " + shape + ": a cylinder needs a radius and a length > 0 m");
        break;
      case model::Geometry::Kind::kSphere:
        if (!(g.radius > 0 && std::isfinite(g.radius))) throw std::invalid_argument(who + ": " + shape + ": a sphere needs a radius > 0 m");
        break;
      case model::Geometry::Kind::kMesh:
        if (!g.mesh || g.mesh->positions.empty()) throw std::invalid_argument(who + ": " + shape + ": its mesh is not loaded");
        break;
    }
    if (!shapes[i].origin.matrix().allFinite()) throw std::invalid_argument(who + ": " + shape + ": its origin is not finite");
  }
}

BulletScene::~BulletScene() {
  for (Body& b : bodies_) world_.removeRigidBody(b.rigid.get());
  if (floor_) world_.removeCollisionObject(floor_.get());
}

void BulletScene::add_floor(double friction, double restitution) {
  if (floor_) return;
  floor_shape_ = std::make_unique<FloorShape>();
  floor_ = std::make_unique<btCollisionObject>();
  floor_->setCollisionShape(floor_shape_.get());
  floor_->setCollisionFlags(floor_->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  floor_->setFriction(btScalar(friction));
  floor_->setRestitution(btScalar(restitution));
  // Static against static never meets: the robot's fixed base stands on it without a contact.
  world_.addCollisionObject(floor_.get(), btBroadphaseProxy::StaticFilter,
                            btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
}

int BulletScene::add_body(const SceneBody& spec) {
  spec.validate();
  Body body;
  body.name = spec.name;
  body.collide = spec.collide;
  btCollisionShape* shape = nullptr;
  for (std::size_t i = 0; i < spec.shapes.size(); ++i) {
    body.shapes.push_back(make_collision_shape(spec.shapes[i].geometry, margin_,
                                               "scene body '" + spec.name + "': shape " + std::to_string(i)));
  }
  // One shape at the body's origin is used as it is (Bullet has box-box and sphere
  // algorithms of its own); anything else is a compound.
  if (spec.shapes.size() == 1 && spec.shapes[0].origin.isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
    shape = body.shapes[0].get();
  } else {
    auto compound = std::make_unique<btCompoundShape>(false);
    for (std::size_t i = 0; i < spec.shapes.size(); ++i) compound->addChildShape(to_bt(spec.shapes[i].origin), body.shapes[i].get());
    shape = compound.get();
    body.shapes.push_back(std::move(compound));
  }
  btVector3 inertia(0, 0, 0);
  if (spec.mass > 0) shape->calculateLocalInertia(btScalar(spec.mass), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(spec.mass), nullptr, shape, inertia);
  info.m_startWorldTransform = to_bt(spec.world_T_body);
  info.m_friction = btScalar(spec.friction);
  info.m_restitution = btScalar(spec.restitution);
  body.rigid = std::make_unique<btRigidBody>(info);
  // Never asleep: a body at rest wakes only through contacts otherwise, and a placed one
  // must move at once.
  body.rigid->setActivationState(DISABLE_DEACTIVATION);
  const bool is_static = spec.mass == 0;
  if (!spec.collide) {
    world_.addRigidBody(body.rigid.get(), 0, 0);
  } else if (is_static) {
    world_.addRigidBody(body.rigid.get(), btBroadphaseProxy::StaticFilter,
                        btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  } else {
    world_.addRigidBody(body.rigid.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  }
  bodies_.push_back(std::move(body));
  return static_cast<int>(bodies_.size()) - 1;
}

void BulletScene::set_pose(int i, const btTransform& world_T_body) {
  btRigidBody& b = rigid_body(i);
  b.setWorldTransform(world_T_body);
  b.setInterpolationWorldTransform(world_T_body);
  b.setLinearVelocity(btVector3(0, 0, 0));
  b.setAngularVelocity(btVector3(0, 0, 0));
  b.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  b.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  b.clearForces();
  world_.updateSingleAabb(&b);  // a static body's box is not updated by the step
}

std::vector<std::pair<const btCollisionObject*, std::string>> BulletScene::obstacles() const {
  std::vector<std::pair<const btCollisionObject*, std::string>> out;
  if (floor_) out.emplace_back(floor_.get(), "the floor");
  for (const Body& b : bodies_)
    if (b.collide) out.emplace_back(b.rigid.get(), "object '" + b.name + "'");
  return out;
}

}  // namespace eyehand::sim
