#include "rig/step_limit.h"

#include "model/robot_model.h"

#include <cmath>

namespace eyehand::rig {

std::vector<double> step_velocity_limits(const Params& section, const JointGroupSpec& spec,
                                         const model::RobotModel* robot) {
  std::vector<double> limit(spec.size(), 0.0);
  const std::string key = "max_velocity";
  auto check = [&](double v, const std::string& what) {
    if (!(std::isfinite(v) && v > 0)) section.fail(key, what + " must be a number > 0 (rad/s or m/s), got " + detail::number_text(v));
    return v;
  };
  if (section.has(key)) {
    const YAML::Node node = section.node()[key];
    if (node.IsMap()) {
      const Params per_joint = section.section(key);
      for (const std::string& joint : per_joint.keys("joint")) {
        std::size_t i = 0;
        try {
          i = spec.index(joint);
        } catch (const std::out_of_range& e) {
          per_joint.fail(joint, e.what());
        }
        limit[i] = per_joint.require<double>(joint);
        if (!(limit[i] > 0)) per_joint.fail(joint, "must be a number > 0 (rad/s or m/s), got " + detail::number_text(limit[i]));
      }
    } else {
      const double v = check(section.require<double>(key), "one limit for every joint");
      for (double& l : limit) l = v;
    }
  }
  for (std::size_t i = 0; i < spec.size(); ++i) {
    if (limit[i] > 0) continue;
    const std::string& name = spec.joints[i].name;
    if (robot && robot->has_joint(name) && robot->joint(name).velocity > 0) {
      limit[i] = robot->joint(name).velocity;
    } else if (spec.joints[i].max_velocity > 0) {
      limit[i] = spec.joints[i].max_velocity;
    } else {
      section.fail(key, "joint '" + name + "' has no velocity limit: neither the rig's model nor the backend gives one; "
                            "set max_velocity (rad/s or m/s) for it here");
    }
  }
  return limit;
}

}  // namespace eyehand::rig
