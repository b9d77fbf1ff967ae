#include "rig/observation.h"

#include <stdexcept>

namespace eyehand::rig {

const JointGroupState& Observation::joint_state(const std::string& group) const {
  for (const auto& g : joints) {
    if (g.name == group) return g.state;
  }
  std::string known;
  for (const auto& g : joints) known += (known.empty() ? "" : ", ") + g.name;
  throw std::out_of_range("observation has no joint group '" + group + "' (groups: " + known + ")");
}

}  // namespace eyehand::rig
