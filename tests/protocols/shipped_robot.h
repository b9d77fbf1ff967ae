// The shipped rig's robot, shared and without meshes, as kinematics-only users (the
// pointing teacher) take it.
#pragma once

#include "model/robot_model.h"
#include "tests/assets.h"

#include <memory>

namespace eyehand::test {

inline std::shared_ptr<const model::RobotModel> shipped_robot() {
  model::ModelLoadOptions options;
  options.load_meshes = false;
  return std::make_shared<const model::RobotModel>(model::load_urdf(kRigUrdf, options));
}

}  // namespace eyehand::test
