#include "rig/backends/sim/base_placement.h"

#include <cmath>

namespace eyehand::rig::simb {

std::unique_ptr<sim::PhysicsWorld> make_placed_world(std::shared_ptr<const model::RobotModel> robot,
                                                     const sim::PhysicsOptions& options, BaseMode mode,
                                                     const Eigen::VectorXd& q, std::vector<std::string>& notes) {
  auto world = std::make_unique<sim::PhysicsWorld>(robot, options);
  world->set_joint_positions(q);
  if (mode != BaseMode::kAuto) return world;
  const double lowest = world->lowest_point();
  if (!std::isfinite(lowest)) {
    notes.push_back("base: auto: the robot has no collision shapes to stand on, so it stays at base.xyz");
    return world;
  }
  model::RobotModel placed = *robot;
  placed.world_T_root.translation().z() -= lowest;
  world = std::make_unique<sim::PhysicsWorld>(std::make_shared<const model::RobotModel>(std::move(placed)), options);
  world->set_joint_positions(q);
  return world;
}

}  // namespace eyehand::rig::simb
