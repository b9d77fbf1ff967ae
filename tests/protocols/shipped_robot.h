// A rig's robot (the URDF with the rig file's fixed joints: its head where the rig stands
// it; by default the default rig's), shared and without meshes, as kinematics-only users
// (the pointing teacher) take it, and as `eyehand pointing` builds it.
#pragma once

#include "model/robot_model.h"
#include "rig/load.h"
#include "tests/assets.h"
#include "tools/protocols/experiment_roles.h"
#include "tools/protocols/pointing_teacher.h"

#include <memory>
#include <string>

namespace eyehand::test {

inline std::shared_ptr<const model::RobotModel> shipped_robot(const std::string& rig_file = kSimRig) {
  return std::make_shared<const model::RobotModel>(rig::load_model(rig::rig_config_for(rig_file), false));
}

// The pointing teacher's config of a rig's roles (experiments.pointing), on its robot.
inline protocols::PointingTeacherConfig shipped_teacher_config(const std::string& rig_file = kSimRig) {
  return protocols::pointing_teacher_config(rig::rig_config_for(rig_file), *shipped_robot(rig_file));
}

// The teacher as `eyehand pointing` builds it for a rig.
inline protocols::PointingTeacher shipped_teacher(const std::string& rig_file = kSimRig) {
  return protocols::PointingTeacher(shipped_robot(rig_file), shipped_teacher_config(rig_file));
}

}  // namespace eyehand::test
