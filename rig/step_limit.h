// Where a joint group's step limit comes from (JointGroup::limit_steps): per joint,
// the rig file's `max_velocity` in the group's section (one number for every joint,
// or a map of joint name to number), else the velocity limit of the joint in the
// rig's model (URDF), else what the backend declares in the joint's spec.
#pragma once

#include "rig/joint_group.h"
#include "rig/params.h"

#include <vector>

namespace eyehand::model {
struct RobotModel;
}

namespace eyehand::rig {

// rad/s or m/s per joint of `spec`. `section` is the group's rig-file section,
// `robot` the rig's model or nullptr. Throws ConfigError at max_velocity for a value
// that is not > 0, a joint the group does not have, or a joint left with no limit
// from any of the three (naming it and how to give one).
std::vector<double> step_velocity_limits(const Params& section, const JointGroupSpec& spec,
                                         const model::RobotModel* robot);

}  // namespace eyehand::rig
