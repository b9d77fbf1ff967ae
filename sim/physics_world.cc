#include "sim/physics_world.h"

#include "sim/bullet_scene.h"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace eyehand::sim {
using model::Collision;
using model::Geometry;
using model::Joint;
using model::JointType;
using model::RobotModel;
namespace {

btVector3 bt_vec(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

btQuaternion bt_quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}

btTransform bt_transform(const Eigen::Isometry3d& t) {
  return btTransform(bt_quat(Eigen::Matrix3d(t.linear())), bt_vec(Eigen::Vector3d(t.translation())));
}

Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  const btVector3& p = t.getOrigin();
  out.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  return out;
}


// One rigid body of the multibody: a link with a movable parent joint (or the root)
// and every link fixed to it.
struct Body {
  int ref_link = -1;     // model link whose frame is the body's reference frame
  int joint = -1;        // model joint to the parent body (movable), -1 for the base
  int parent = -1;       // parent body, -1 for the base
  int q_index = -1;      // index of `joint` in q
  double mass = 0.0;
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();
  Eigen::Isometry3d ref_T_com = Eigen::Isometry3d::Identity();  // COM + principal axes
  Eigen::Vector3d axis_in_com = Eigen::Vector3d::Zero();        // joint axis
  Eigen::Vector3d pivot_in_com = Eigen::Vector3d::Zero();       // joint origin
  bool prismatic = false;
  std::vector<int> ancestors;  // bodies from this one to the first child of the base (movable joints)
};

// Which pairs of the robot's colliders the broadphase lets through, by body (0: base).
// Rejected pairs never reach the narrowphase, which is where the time goes.
struct PairFilter : btOverlapFilterCallback {
  const btMultiBody* multibody = nullptr;
  std::vector<std::vector<char>> collide;  // [body][body]
  std::set<std::pair<const void*, const void*>> excluded;  // collider pairs, lower address first

  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    if (!(p0->m_collisionFilterGroup & p1->m_collisionFilterMask) || !(p1->m_collisionFilterGroup & p0->m_collisionFilterMask)) {
      return false;
    }
    const auto* a = btMultiBodyLinkCollider::upcast(static_cast<const btCollisionObject*>(p0->m_clientObject));
    const auto* b = btMultiBodyLinkCollider::upcast(static_cast<const btCollisionObject*>(p1->m_clientObject));
    if (!a || !b || a->m_multiBody != multibody || b->m_multiBody != multibody) {
      // A link against the floor or a scene body: excluded when they overlapped at the start.
      return excluded.empty() || !excluded.count(std::minmax<const void*>(p0->m_clientObject, p1->m_clientObject));
    }
    if (collide[a->m_link + 1][b->m_link + 1] == 0) return false;
    return excluded.empty() || !excluded.count(std::minmax<const void*>(a, b));
  }
};

}  // namespace

struct PhysicsWorld::Impl {
  std::shared_ptr<const RobotModel> owner;
  const RobotModel& model;  // *owner
  PhysicsOptions options;
  std::vector<int> movable;  // model joint per q entry
  std::vector<Body> bodies;
  std::vector<int> body_of_link;
  std::vector<Eigen::Isometry3d> ref_T_link;
  std::vector<int> body_of_q;  // body per q entry
  Eigen::VectorXd lower, upper, effort, damping, velocity_limit;
  Eigen::VectorXd torques;  // motor torques applied at each step, clamped to `effort`
  long long steps = 0;
  bool initial_pose_checked = false;      // check_initial_pose() has run
  std::vector<ContactPair> excluded_overlaps;
  std::vector<std::string> warnings;
  mutable long long transforms_step = -1;  // `steps` at the last refresh_transforms(), -1: stale

  PairFilter pair_filter;  // outlives the world that calls it
  // Bullet objects, destroyed in reverse order by ~Impl.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<BulletScene> scene;  // the floor and the scene's bodies; goes before the world
  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::map<const btCollisionObject*, int> link_of_collider;  // model link each collider reports
  // Hard joint limits, one per limited joint; each is in the world only while its joint
  // is near a limit (update_limits()), so the solver has no rows to solve in free motion.
  struct Limit {
    int q_index = -1;
    bool active = false;
    std::unique_ptr<btMultiBodyJointLimitConstraint> constraint;
  };
  std::vector<Limit> limits;
  mutable std::vector<Eigen::Vector3d> scratch_axis, scratch_pivot;  // gravity_torques()
  mutable std::vector<Eigen::Isometry3d> com_poses;  // world_T_com per body, from refresh_transforms()
  mutable btAlignedObjectArray<btQuaternion> scratch_rot;
  mutable btAlignedObjectArray<btVector3> scratch_vec;

  Impl(std::shared_ptr<const RobotModel> m, const PhysicsOptions& o) : owner(std::move(m)), model(*owner), options(o) {}

  ~Impl() {
    if (!world) return;
    for (auto& c : limits) {
      if (c.active) world->removeMultiBodyConstraint(c.constraint.get());
    }
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    if (multibody) world->removeMultiBody(multibody.get());
  }

  void build_bodies();
  void build_multibody();
  void build_colliders();
  void build_pair_filter();
  void refresh_transforms() const;
  const Eigen::Isometry3d& world_T_com(int body) const;
  Eigen::MatrixXd mass_matrix() const;
  Eigen::VectorXd gravity_torques() const;
  void apply_torques();
  void update_limits();
  void check_watchdog() const;
  void warn_weak_joints();
  void check_obstacle_overlaps();
};

// Joints whose motor cannot carry the gravity torque of the current pose: the arm sags
// or falls whatever the controller does (a URDF with placeholder efforts, a wrong mass).
void PhysicsWorld::Impl::warn_weak_joints() {
  const Eigen::VectorXd needed = gravity_torques();
  for (Eigen::Index i = 0; i < needed.size(); ++i) {
    if (!(std::abs(needed[i]) > effort[i])) continue;
    const Joint& joint = model.joints[movable[i]];
    const char* unit = joint.type == JointType::kPrismatic ? "N" : "N m";
    char text[160];
    std::snprintf(text, sizeof text, "needs %.3g %s to hold the initial pose against gravity, above its effort limit %.3g %s",
                  std::abs(needed[i]), unit, effort[i], unit);
    warnings.push_back("joint '" + joint.name + "' " + text + ": it cannot hold the pose");
  }
}

void PhysicsWorld::Impl::check_watchdog() const {
  if (!options.fixed_base && !to_eigen(multibody->getBaseWorldTransform()).matrix().allFinite()) {
    std::ostringstream m;
    m << "physics diverged at t = " << static_cast<double>(steps) * options.time_step << " s: the free base's pose is not finite ("
      << (owner->source_file.empty() ? model.name : owner->source_file.string()) << ")";
    throw PhysicsDiverged("", m.str());
  }
  for (std::size_t i = 0; i < movable.size(); ++i) {
    const int link = body_of_q[i] - 1;
    const double q = multibody->getJointPos(link), qd = multibody->getJointVel(link);
    const std::string& name = model.joints[movable[i]].name;
    auto trip = [&](const std::string& why) {
      std::ostringstream m;
      m << "physics diverged at t = " << static_cast<double>(steps) * options.time_step << " s: joint '" << name
        << "' " << why << " (" << (owner->source_file.empty() ? model.name : owner->source_file.string()) << ")";
      throw PhysicsDiverged(name, m.str());
    };
    if (!std::isfinite(q) || !std::isfinite(qd)) trip("position or velocity is not finite");
    const double m = options.watchdog_limit_margin;
    if (q < lower[i] - m || q > upper[i] + m) {
      std::ostringstream w;
      w << "is at " << q << ", beyond its limits [" << lower[i] << ", " << upper[i] << "] by more than " << m;
      trip(w.str());
    }
    double v_max = options.watchdog_velocity_cap;
    if (options.watchdog_velocity_factor > 0 && std::isfinite(velocity_limit[i]))
      v_max = std::min(v_max, options.watchdog_velocity_factor * velocity_limit[i]);
    if (std::abs(qd) > v_max) {
      std::ostringstream w;
      w << "moves at " << qd << ", above " << v_max << " (its URDF velocity limit " << velocity_limit[i] << ")";
      trip(w.str());
    }
  }
}

void PhysicsWorld::Impl::update_limits() {
  // A limit joins the solver once its joint could reach it within a few steps at its
  // current speed (plus a 0.02 rad or m band), and leaves it when the joint is clear
  // again; a limit constraint with its joint far inside the range does nothing.
  const double dt = options.time_step;
  for (Limit& limit : limits) {
    const int i = limit.q_index;
    const int link = body_of_q[i] - 1;
    const double q = multibody->getJointPos(link), qd = multibody->getJointVel(link);
    const double reach = 0.02 + 4 * std::abs(qd) * dt;
    const bool near = q - lower[i] < reach || upper[i] - q < reach;
    if (near && !limit.active) world->addMultiBodyConstraint(limit.constraint.get());
    if (!near && limit.active) world->removeMultiBodyConstraint(limit.constraint.get());
    limit.active = near;
  }
}

void PhysicsWorld::Impl::build_bodies() {
  const int n_links = static_cast<int>(model.links.size());
  body_of_link.assign(n_links, -1);
  ref_T_link.assign(n_links, Eigen::Isometry3d::Identity());
  if (model.root_link != 0) throw std::runtime_error("PhysicsWorld: the model's root must be link 0");
  for (int l = 0; l < n_links; ++l) {
    const int j = model.links[l].parent_joint;
    if (j < 0) {
      bodies.push_back(Body{});
      bodies.back().ref_link = l;
      body_of_link[l] = 0;
      continue;
    }
    const Joint& joint = model.joints[j];
    const int parent_body = body_of_link[joint.parent_link];
    if (!joint.movable()) {
      body_of_link[l] = parent_body;
      ref_T_link[l] = ref_T_link[joint.parent_link] * joint.origin;
      continue;
    }
    Body body;
    body.ref_link = l;
    body.joint = j;
    body.parent = parent_body;
    body.prismatic = joint.type == JointType::kPrismatic;
    body_of_link[l] = static_cast<int>(bodies.size());
    bodies.push_back(body);
  }

  // Mass properties of each body from its links' <inertial>s, in the reference frame.
  std::vector<double> mass(bodies.size(), 0.0);
  std::vector<Eigen::Vector3d> first_moment(bodies.size(), Eigen::Vector3d::Zero());
  for (int l = 0; l < n_links; ++l) {
    const auto& inertial = model.links[l].inertial;
    if (!inertial || inertial->mass <= 0) continue;
    const int b = body_of_link[l];
    mass[b] += inertial->mass;
    first_moment[b] += inertial->mass * (ref_T_link[l] * inertial->origin).translation();
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    Body& body = bodies[b];
    const bool massless = mass[b] < options.min_body_mass;
    const Eigen::Vector3d com = massless ? Eigen::Vector3d::Zero() : Eigen::Vector3d(first_moment[b] / mass[b]);
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    if (!massless) {
      for (int l = 0; l < n_links; ++l) {
        const auto& inertial = model.links[l].inertial;
        if (body_of_link[l] != static_cast<int>(b) || !inertial || inertial->mass <= 0) continue;
        const Eigen::Isometry3d frame = ref_T_link[l] * inertial->origin;
        const Eigen::Vector3d d = frame.translation() - com;
        inertia += frame.linear() * inertial->inertia * frame.linear().transpose() +
                   inertial->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
    }
    body.mass = massless ? options.min_body_mass : mass[b];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
    Eigen::Matrix3d axes = eigen.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    body.principal_inertia = eigen.eigenvalues().cwiseMax(options.min_body_inertia);
    body.ref_T_com.linear() = axes;
    body.ref_T_com.translation() = com;
  }

  movable = model.movable_joints();
  const int dof = static_cast<int>(movable.size());
  body_of_q.assign(dof, -1);
  lower.resize(dof);
  upper.resize(dof);
  effort.resize(dof);
  damping.resize(dof);
  velocity_limit.resize(dof);
  std::string unlimited, no_velocity;  // joints whose URDF states no effort / velocity limit
  for (int i = 0; i < dof; ++i) {
    const Joint& joint = model.joints[movable[i]];
    const int b = body_of_link[joint.child_link];
    body_of_q[i] = b;
    bodies[b].q_index = i;
    lower[i] = joint.lower;
    upper[i] = joint.upper;
    // URDF effort 0 (typical of a continuous joint without <limit>, and of exported
    // URDFs) means no stated limit: the motor is then unlimited, and the user is told.
    effort[i] = joint.effort > 0 ? joint.effort : std::numeric_limits<double>::infinity();
    if (!(joint.effort > 0)) unlimited += (unlimited.empty() ? "'" : ", '") + joint.name + "'";
    damping[i] = joint.damping;
    velocity_limit[i] = joint.velocity > 0 ? joint.velocity : std::numeric_limits<double>::infinity();
    if (!(joint.velocity > 0)) no_velocity += (no_velocity.empty() ? "'" : ", '") + joint.name + "'";
  }
  if (!unlimited.empty()) {
    warnings.push_back("effort 0 (no limit stated) for joint(s) " + unlimited + ": their motor torques are not limited");
  }
  if (!no_velocity.empty()) {
    warnings.push_back("velocity 0 (no limit stated) for joint(s) " + no_velocity +
                       ": a position servo moves them at any speed");
  }
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    for (int a = static_cast<int>(b); a > 0; a = bodies[a].parent) bodies[b].ancestors.push_back(a);
  }
}

void PhysicsWorld::Impl::build_multibody() {
  const int n = static_cast<int>(bodies.size()) - 1;
  const Body& base = bodies[0];
  multibody = std::make_unique<btMultiBody>(n, btScalar(base.mass), bt_vec(base.principal_inertia), options.fixed_base, false);
  multibody->setBaseWorldTransform(bt_transform(model.world_T_root * base.ref_T_com));  // the rig's base pose
  for (int b = 1; b <= n; ++b) {
    Body& body = bodies[b];
    const Joint& joint = model.joints[body.joint];
    const Body& parent = bodies[body.parent];
    const Eigen::Isometry3d parent_ref_T_joint = ref_T_link[joint.parent_link] * joint.origin;
    const Eigen::Isometry3d parent_com_T_joint = parent.ref_T_com.inverse() * parent_ref_T_joint;
    const Eigen::Isometry3d com_T_joint = body.ref_T_com.inverse();  // the joint frame is the reference frame
    body.axis_in_com = com_T_joint.linear() * joint.axis;
    body.pivot_in_com = com_T_joint.translation();
    const btQuaternion parent_to_this = bt_quat(Eigen::Matrix3d(com_T_joint.linear() * parent_com_T_joint.linear().transpose()));
    const btVector3 parent_com_to_pivot = bt_vec(Eigen::Vector3d(parent_com_T_joint.translation()));
    const btVector3 pivot_to_com = bt_vec(Eigen::Vector3d(-body.pivot_in_com));
    const btVector3 inertia = bt_vec(body.principal_inertia);
    if (body.prismatic) {
      multibody->setupPrismatic(b - 1, btScalar(body.mass), inertia, body.parent - 1, parent_to_this,
                                bt_vec(body.axis_in_com), parent_com_to_pivot, pivot_to_com, true);
    } else {
      multibody->setupRevolute(b - 1, btScalar(body.mass), inertia, body.parent - 1, parent_to_this,
                               bt_vec(body.axis_in_com), parent_com_to_pivot, pivot_to_com, true);
    }
  }
  multibody->finalizeMultiDof();
  // Bullet's own rule (off: no contact between any two of its colliders, the base
  // included) would drop the arm-table contacts; the pair filter decides instead.
  multibody->setHasSelfCollision(true);
  // No artificial velocity damping: the URDF's joint damping is applied explicitly.
  multibody->setLinearDamping(0);
  multibody->setAngularDamping(0);
  multibody->setCanSleep(false);
  world->addMultiBody(multibody.get());
  if (options.joint_limit_constraints) {
    for (int i = 0; i < static_cast<int>(movable.size()); ++i) {
      if (!std::isfinite(lower[i]) || !std::isfinite(upper[i])) continue;
      Limit limit;
      limit.q_index = i;
      limit.constraint = std::make_unique<btMultiBodyJointLimitConstraint>(multibody.get(), body_of_q[i] - 1,
                                                                           btScalar(lower[i]), btScalar(upper[i]));
      limits.push_back(std::move(limit));
    }
  }
}

void PhysicsWorld::Impl::build_colliders() {
  // Movable bodies: one compound of all their links' shapes. The fixed base (table,
  // column, posts) instead gets one static collider per shape: its compound would span
  // the whole scene, so its AABB would overlap every link every step and each step would
  // test every link against every base shape; separate AABBs let the broadphase drop
  // the far ones (table legs, the head post) at no cost.
  std::vector<std::unique_ptr<btCompoundShape>> compounds(bodies.size());
  refresh_transforms();
  auto add_base_piece = [&](std::unique_ptr<btCollisionShape> shape, const Eigen::Isometry3d& world_T_shape, int link) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), -1);
    collider->setCollisionShape(shape.get());
    collider->setWorldTransform(bt_transform(world_T_shape));
    collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    world->addCollisionObject(collider.get(), btBroadphaseProxy::StaticFilter,
                              btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    link_of_collider[collider.get()] = link;
    colliders.push_back(std::move(collider));
    shapes.push_back(std::move(shape));
  };
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l) {
    const int b = body_of_link[l];
    for (std::size_t k = 0; k < model.links[l].collisions.size(); ++k) {
      const Collision& c = model.links[l].collisions[k];
      std::unique_ptr<btCollisionShape> shape = make_collision_shape(
          c.geometry, options.collision_margin,
          model.source_file.string() + ": link '" + model.links[l].name + "': collision " + std::to_string(k));
      if (b == 0 && options.fixed_base) {
        add_base_piece(std::move(shape), world_T_com(0) * bodies[0].ref_T_com.inverse() * ref_T_link[l] * c.origin, l);
        continue;
      }
      if (!compounds[b]) compounds[b] = std::make_unique<btCompoundShape>(false);
      const Eigen::Isometry3d com_T_shape = bodies[b].ref_T_com.inverse() * ref_T_link[l] * c.origin;
      compounds[b]->addChildShape(bt_transform(com_T_shape), shape.get());
      shapes.push_back(std::move(shape));
    }
  }
  // A free base is one moving compound like the other bodies.
  for (std::size_t b = options.fixed_base ? 1 : 0; b < bodies.size(); ++b) {
    if (!compounds[b]) continue;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), static_cast<int>(b) - 1);
    collider->setCollisionShape(compounds[b].get());
    collider->setWorldTransform(bt_transform(world_T_com(static_cast<int>(b))));
    world->addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (b == 0) multibody->setBaseCollider(collider.get());
    else multibody->getLink(static_cast<int>(b) - 1).m_collider = collider.get();
    link_of_collider[collider.get()] = bodies[b].ref_link;
    colliders.push_back(std::move(collider));
    shapes.push_back(std::move(compounds[b]));
  }
  // The base never moves: its AABBs need no update each step.
  world->setForceUpdateAllAabbs(false);
}

void PhysicsWorld::Impl::build_pair_filter() {
  // The base collides with every body but its direct children (they share a joint);
  // with self-collision, a body collides with every other body except its ancestors up
  // to options.self_collision_skip_joints movable joints up the tree (parent, and by
  // default the grandparent too: consecutive links of a chain overlap at their joints
  // or sit so close across a short link that only the joint limits separate them, and
  // those contacts would fight the joints).
  const std::size_t n = bodies.size();
  pair_filter.multibody = multibody.get();
  pair_filter.collide.assign(n, std::vector<char>(n, 0));
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const auto& up = bodies[b].ancestors;  // b itself first, then up the tree
      const auto it = std::find(up.begin(), up.end(), static_cast<int>(a));
      const auto joints_up = it - up.begin();  // movable joints from b up to a (past the end: none)
      bool on = false;
      switch (options.self_collision) {
        case SelfCollision::kNone: break;
        case SelfCollision::kBase: on = a == 0 && bodies[b].parent != 0; break;
        case SelfCollision::kAdjacentExcluded:
          on = a == 0 ? bodies[b].parent != 0 : it == up.end() || joints_up > options.self_collision_skip_joints;
          break;
        case SelfCollision::kAll: on = bodies[b].parent != static_cast<int>(a); break;
      }
      pair_filter.collide[a][b] = pair_filter.collide[b][a] = on;
    }
  }
  world->getPairCache()->setOverlapFilterCallback(&pair_filter);
}

void PhysicsWorld::Impl::refresh_transforms() const {
  if (transforms_step == steps) return;  // the state has not moved since
  transforms_step = steps;
  multibody->forwardKinematics(scratch_rot, scratch_vec);
  // Converted once here: the control law reads each body's pose several times a step.
  com_poses.resize(bodies.size());
  com_poses[0] = to_eigen(multibody->getBaseWorldTransform());
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    com_poses[b] = to_eigen(multibody->getLink(static_cast<int>(b) - 1).m_cachedWorldTransform);
  }
}

// As of the last refresh_transforms().
const Eigen::Isometry3d& PhysicsWorld::Impl::world_T_com(int body) const { return com_poses[body]; }

// Joint-space mass matrix M at the current posture, from the bodies' Jacobians (as of
// the last refresh_transforms()).
Eigen::MatrixXd PhysicsWorld::Impl::mass_matrix() const {
  const int dof = static_cast<int>(movable.size());
  Eigen::MatrixXd mass_matrix = Eigen::MatrixXd::Zero(dof, dof);
  std::vector<Eigen::Vector3d> linear, angular;  // Jacobian columns of one body, per ancestor
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const Eigen::Isometry3d& t = world_T_com(static_cast<int>(b));
    const Eigen::Vector3d c = t.translation();
    const Eigen::Matrix3d i_world = t.linear() * bodies[b].principal_inertia.asDiagonal() * t.linear().transpose();
    const auto& up = bodies[b].ancestors;
    linear.resize(up.size());
    angular.resize(up.size());
    for (std::size_t k = 0; k < up.size(); ++k) {
      const Eigen::Isometry3d& ta = world_T_com(up[k]);
      const Eigen::Vector3d axis = ta.linear() * bodies[up[k]].axis_in_com;
      linear[k] = bodies[up[k]].prismatic ? axis : Eigen::Vector3d(axis.cross(c - ta * bodies[up[k]].pivot_in_com));
      angular[k] = bodies[up[k]].prismatic ? Eigen::Vector3d::Zero() : axis;
    }
    // M += m Jv^T Jv + Jw^T I Jw over the ancestors' columns only (the others are zero).
    for (std::size_t k = 0; k < up.size(); ++k) {
      const Eigen::Vector3d i_w = i_world * angular[k];
      for (std::size_t l = 0; l <= k; ++l) {
        const double v = bodies[b].mass * linear[k].dot(linear[l]) + i_w.dot(angular[l]);
        const int r = bodies[up[k]].q_index, q = bodies[up[l]].q_index;
        mass_matrix(r, q) += v;
        if (r != q) mass_matrix(q, r) += v;
      }
    }
  }
  return mass_matrix;
}

Eigen::VectorXd PhysicsWorld::Impl::gravity_torques() const {
  // tau_j = -sum over bodies below joint j of J_j(com)^T m g.
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(static_cast<int>(movable.size()));
  const Eigen::Vector3d g(0, 0, options.gravity);
  std::vector<Eigen::Vector3d>& axis = scratch_axis;
  std::vector<Eigen::Vector3d>& pivot = scratch_pivot;
  axis.resize(bodies.size());
  pivot.resize(bodies.size());
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const Eigen::Isometry3d& t = world_T_com(static_cast<int>(b));
    axis[b] = t.linear() * bodies[b].axis_in_com;
    pivot[b] = t * bodies[b].pivot_in_com;
  }
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const Eigen::Vector3d weight = bodies[b].mass * g;
    const Eigen::Vector3d& c = world_T_com(static_cast<int>(b)).translation();
    for (int a : bodies[b].ancestors) {
      const double lever = bodies[a].prismatic ? axis[a].dot(weight) : axis[a].cross(c - pivot[a]).dot(weight);
      tau[bodies[a].q_index] -= lever;
    }
  }
  return tau;
}

void PhysicsWorld::Impl::apply_torques() {
  // The motor torque plus the URDF's passive joint damping, which Bullet does not model.
  for (std::size_t i = 0; i < movable.size(); ++i) {
    const int link = body_of_q[i] - 1;
    const double velocity = multibody->getJointVel(link);
    multibody->addJointTorque(link, btScalar(torques[i] - damping[i] * velocity));
  }
}

PhysicsWorld::PhysicsWorld(std::shared_ptr<const RobotModel> model, const PhysicsOptions& options) {
  if (!model) throw std::invalid_argument("PhysicsWorld: the robot model is null");
  options.validate();
  impl_ = std::make_unique<Impl>(std::move(model), options);
  Impl& s = *impl_;
  s.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  s.dispatcher = std::make_unique<btCollisionDispatcher>(s.collision_config.get());
  s.broadphase = std::make_unique<btDbvtBroadphase>();
  s.solver = std::make_unique<btMultiBodyConstraintSolver>();
  s.world = std::make_unique<btMultiBodyDynamicsWorld>(s.dispatcher.get(), s.broadphase.get(), s.solver.get(),
                                                       s.collision_config.get());
  s.world->setGravity(btVector3(0, 0, btScalar(options.gravity)));
  s.world->getSolverInfo().m_numIterations = options.solver_iterations;
  s.build_bodies();
  s.build_multibody();
  // The filter first: the broadphase pairs colliders as they are added, and a pair it
  // makes before the filter is in place would never be filtered.
  s.build_pair_filter();
  s.build_colliders();
  s.scene = std::make_unique<BulletScene>(*s.world, options.collision_margin);
  if (options.floor) s.scene->add_floor(options.floor_friction, options.floor_restitution);
  s.torques = Eigen::VectorXd::Zero(dof());
  set_joint_positions(Eigen::VectorXd::Zero(dof()));
}

PhysicsWorld::~PhysicsWorld() = default;

const RobotModel& PhysicsWorld::model() const { return impl_->model; }
bool PhysicsWorld::double_precision() { return sizeof(btScalar) == sizeof(double); }
const std::shared_ptr<const RobotModel>& PhysicsWorld::shared_model() const { return impl_->owner; }
const PhysicsOptions& PhysicsWorld::options() const { return impl_->options; }
int PhysicsWorld::dof() const { return static_cast<int>(impl_->movable.size()); }
const Eigen::VectorXd& PhysicsWorld::lower_limits() const { return impl_->lower; }
const Eigen::VectorXd& PhysicsWorld::upper_limits() const { return impl_->upper; }
const Eigen::VectorXd& PhysicsWorld::effort_limits() const { return impl_->effort; }
const Eigen::VectorXd& PhysicsWorld::velocity_limits() const { return impl_->velocity_limit; }
const Eigen::VectorXd& PhysicsWorld::joint_damping() const { return impl_->damping; }
const Eigen::VectorXd& PhysicsWorld::joint_torques() const { return impl_->torques; }
long long PhysicsWorld::steps() const { return impl_->steps; }
double PhysicsWorld::time() const { return static_cast<double>(impl_->steps) * impl_->options.time_step; }

namespace {
void check_joint_vector(const Eigen::VectorXd& v, int dof, const char* what) {
  if (v.size() != dof) {
    throw std::invalid_argument(std::string("PhysicsWorld::") + what + ": got " + std::to_string(v.size()) +
                                " values for " + std::to_string(dof) + " movable joints");
  }
  for (int i = 0; i < dof; ++i) {
    if (!std::isfinite(v[i])) throw std::invalid_argument(std::string("PhysicsWorld::") + what + ": value " + std::to_string(i) + " is not finite");
  }
}
}  // namespace

void PhysicsWorld::set_joint_torques(const Eigen::VectorXd& torques) {
  check_joint_vector(torques, dof(), "set_joint_torques");
  impl_->torques = torques.cwiseMax(-impl_->effort).cwiseMin(impl_->effort);
}

void PhysicsWorld::set_joint_positions(const Eigen::VectorXd& q) {
  check_joint_vector(q, dof(), "set_joint_positions");
  Impl& s = *impl_;
  const Eigen::VectorXd clamped = q.cwiseMax(s.lower).cwiseMin(s.upper);
  for (int i = 0; i < dof(); ++i) {
    s.multibody->setJointPos(s.body_of_q[i] - 1, btScalar(clamped[i]));
    s.multibody->setJointVel(s.body_of_q[i] - 1, 0);
  }
  s.multibody->clearForcesAndTorques();
  s.transforms_step = -1;
  s.refresh_transforms();
  s.multibody->updateCollisionObjectWorldTransforms(s.scratch_rot, s.scratch_vec);
}

void PhysicsWorld::check_initial_pose() {
  Impl& s = *impl_;
  s.initial_pose_checked = true;
  s.warn_weak_joints();
  s.world->performDiscreteCollisionDetection();
  btDispatcher* dispatcher = s.world->getDispatcher();
  std::map<std::pair<const btCollisionObject*, const btCollisionObject*>, double> overlapping;
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const auto* a = btMultiBodyLinkCollider::upcast(manifold->getBody0());
    const auto* b = btMultiBodyLinkCollider::upcast(manifold->getBody1());
    if (!a || !b || a->m_multiBody != s.multibody.get() || b->m_multiBody != s.multibody.get()) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const double distance = manifold->getContactPoint(p).getDistance();
      if (distance >= 0) continue;
      double& depth = overlapping[std::minmax<const btCollisionObject*>(a, b)];
      depth = std::max(depth, -distance);
    }
  }
  btOverlappingPairCache* cache = s.world->getPairCache();
  for (const auto& [pair, depth] : overlapping) {
    s.pair_filter.excluded.insert(pair);
    // Our own colliders: the pair cache takes them non-const.
    cache->removeOverlappingPair(const_cast<btCollisionObject*>(pair.first)->getBroadphaseHandle(),
                                 const_cast<btCollisionObject*>(pair.second)->getBroadphaseHandle(), dispatcher);
    int la = s.link_of_collider.at(pair.first), lb = s.link_of_collider.at(pair.second);
    if (la > lb) std::swap(la, lb);
    s.excluded_overlaps.push_back(ContactPair{la, lb, depth});
    char mm[32];
    std::snprintf(mm, sizeof mm, "%.1f", depth * 1e3);
    s.warnings.push_back("links '" + s.model.links[la].name + "' and '" + s.model.links[lb].name + "' overlap by " + mm +
                         " mm at the initial pose: contacts between them are excluded");
  }
  s.check_obstacle_overlaps();
}

namespace {
// The deepest overlap Bullet finds between two objects (m; 0 when they are apart).
struct DeepestContact : btCollisionWorld::ContactResultCallback {
  double depth = 0.0;
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int, const btCollisionObjectWrapper*, int,
                           int) override {
    depth = std::max(depth, -static_cast<double>(point.getDistance()));
    return 0;
  }
};
}  // namespace

// A link that starts inside the floor or a scene body: named with it, and that pair
// excluded as overlapping links are (pushed apart from the first step, the arm would
// jump). A fixed base sunk into the floor never meets it (static against static), and
// is just as wrong: the floor is checked by geometry, every collider against it.
void PhysicsWorld::Impl::check_obstacle_overlaps() {
  // Deeper than this is an overlap: a convex hull's margin (a mesh standing on the floor
  // touches it with its margin) and rounding (base: auto) are touching.
  const double tolerance = options.collision_margin + 1e-4;  // m
  std::map<std::pair<int, std::string>, double> deepest;  // (link, obstacle) -> depth
  auto exclude = [&](const btCollisionObject* collider, const btCollisionObject* obstacle, const std::string& name, double depth) {
    pair_filter.excluded.insert(std::minmax<const void*>(collider, obstacle));
    world->getPairCache()->removeOverlappingPair(const_cast<btCollisionObject*>(collider)->getBroadphaseHandle(),
                                                 const_cast<btCollisionObject*>(obstacle)->getBroadphaseHandle(),
                                                 world->getDispatcher());
    double& d = deepest[{link_of_collider.at(collider), name}];
    d = std::max(d, depth);
  };
  for (const auto& [obstacle, name] : scene->obstacles()) {
    for (const auto& collider : colliders) {
      double depth = 0;
      if (obstacle == scene->floor()) {
        depth = -lowest_z(*collider->getCollisionShape(), collider->getWorldTransform());
      } else {
        DeepestContact contact;
        world->contactPairTest(collider.get(), const_cast<btCollisionObject*>(obstacle), contact);
        depth = contact.depth;
      }
      if (depth > tolerance) exclude(collider.get(), obstacle, name, depth);
    }
  }
  // One sentence per obstacle, its links deepest first: a bare humanoid has dozens.
  for (const auto& [obstacle, name] : scene->obstacles()) {
    std::vector<std::pair<double, int>> inside;  // depth, link
    for (const auto& [key, depth] : deepest)
      if (key.second == name) inside.emplace_back(depth, key.first);
    if (inside.empty()) continue;
    std::stable_sort(inside.begin(), inside.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::string links;
    for (const auto& [depth, link] : inside) {
      char mm[32];
      std::snprintf(mm, sizeof mm, "%.1f", depth * 1e3);
      links += (links.empty() ? "'" : ", '") + model.links[link].name + "' by " + mm + " mm";
    }
    warnings.push_back(std::string(inside.size() == 1 ? "a link starts" : std::to_string(inside.size()) + " links start") +
                       " inside " + name + ": " + links + "; contacts between them are excluded" +
                       (obstacle == scene->floor() ? " (base: auto stands the robot on the floor)" : ""));
  }
}

int PhysicsWorld::add_body(const SceneBody& body) { return impl_->scene->add_body(body); }
int PhysicsWorld::body_count() const { return impl_->scene->body_count(); }
const std::string& PhysicsWorld::body_name(int body) const { return impl_->scene->body_name(body); }

Eigen::Isometry3d PhysicsWorld::body_pose(int body) const {
  return to_eigen(impl_->scene->rigid_body(body).getWorldTransform());
}

void PhysicsWorld::set_body_pose(int body, const Eigen::Isometry3d& world_T_body) {
  if (!world_T_body.matrix().allFinite()) {
    throw std::invalid_argument("PhysicsWorld::set_body_pose: the pose of '" + body_name(body) + "' is not finite");
  }
  impl_->scene->set_pose(body, bt_transform(world_T_body));
}

double PhysicsWorld::lowest_point() const {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& collider : impl_->colliders) {
    lowest = std::min(lowest, lowest_z(*collider->getCollisionShape(), collider->getWorldTransform()));
  }
  return lowest;
}

const std::vector<ContactPair>& PhysicsWorld::excluded_overlaps() const { return impl_->excluded_overlaps; }
const std::vector<std::string>& PhysicsWorld::warnings() const { return impl_->warnings; }

void PhysicsWorld::step() {
  Impl& s = *impl_;
  if (!s.initial_pose_checked) check_initial_pose();
  s.apply_torques();
  s.update_limits();
  s.world->stepSimulation(btScalar(s.options.time_step), 0, btScalar(s.options.time_step));
  ++s.steps;
  if (s.options.watchdog) s.check_watchdog();
}


JointState PhysicsWorld::joint_state() const {
  const Impl& s = *impl_;
  JointState state;
  state.stamp = time();
  state.position.resize(dof());
  state.velocity.resize(dof());
  state.effort = s.torques;
  for (int i = 0; i < dof(); ++i) {
    state.position[i] = s.multibody->getJointPos(s.body_of_q[i] - 1);
    state.velocity[i] = s.multibody->getJointVel(s.body_of_q[i] - 1);
  }
  return state;
}

std::vector<Eigen::Isometry3d> PhysicsWorld::link_poses() const {
  const Impl& s = *impl_;
  s.refresh_transforms();
  std::vector<Eigen::Isometry3d> com_T_ref(s.bodies.size()), world_T_ref(s.bodies.size());
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    world_T_ref[b] = s.world_T_com(static_cast<int>(b)) * s.bodies[b].ref_T_com.inverse();
  }
  std::vector<Eigen::Isometry3d> poses(s.model.links.size());
  for (std::size_t l = 0; l < poses.size(); ++l) poses[l] = world_T_ref[s.body_of_link[l]] * s.ref_T_link[l];
  return poses;
}

Eigen::Isometry3d PhysicsWorld::link_pose(int link) const {
  if (link < 0 || link >= static_cast<int>(impl_->model.links.size())) {
    throw std::invalid_argument("PhysicsWorld::link_pose: link index " + std::to_string(link) + " is out of range");
  }
  return link_poses()[link];
}

Eigen::VectorXd PhysicsWorld::gravity_torques() const {
  impl_->refresh_transforms();
  return impl_->gravity_torques();
}

Eigen::MatrixXd PhysicsWorld::mass_matrix() const {
  impl_->refresh_transforms();
  return impl_->mass_matrix();
}

std::vector<ContactPair> PhysicsWorld::contacts() const {
  const Impl& s = *impl_;
  std::map<std::pair<int, int>, double> deepest;
  btDispatcher* dispatcher = s.world->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const auto* a = btMultiBodyLinkCollider::upcast(manifold->getBody0());
    const auto* b = btMultiBodyLinkCollider::upcast(manifold->getBody1());
    if (!a || !b) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const double distance = manifold->getContactPoint(p).getDistance();
      if (distance > 0) continue;
      int la = s.link_of_collider.at(a), lb = s.link_of_collider.at(b);
      if (la > lb) std::swap(la, lb);
      auto [it, inserted] = deepest.emplace(std::make_pair(la, lb), -distance);
      if (!inserted) it->second = std::max(it->second, -distance);
    }
  }
  std::vector<ContactPair> out;
  for (const auto& [pair, depth] : deepest) out.push_back(ContactPair{pair.first, pair.second, depth});
  return out;
}

bool PhysicsWorld::collides(int link_a, int link_b) const {
  const int n = static_cast<int>(impl_->model.links.size());
  if (link_a < 0 || link_a >= n || link_b < 0 || link_b >= n) {
    throw std::invalid_argument("PhysicsWorld::collides: link index " + std::to_string(link_a < 0 || link_a >= n ? link_a : link_b) +
                                " is out of range");
  }
  const int a = impl_->body_of_link[link_a], b = impl_->body_of_link[link_b];
  return a != b && impl_->pair_filter.collide[a][b] != 0;
}

double PhysicsWorld::max_penetration() const {
  double deepest = 0;
  for (const ContactPair& c : contacts()) deepest = std::max(deepest, c.penetration);
  return deepest;
}

}  // namespace eyehand::sim
