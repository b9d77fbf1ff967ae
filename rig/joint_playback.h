// A simulator showing joints that another backend drives: hardware in the loop. When a rig
// mixes a device's arm with the simulator's head and camera, the simulator draws the arm
// (and reports it in its ground truth) where the device measured it, every tick, instead of
// an arm of its own that nobody commands.
#pragma once

#include "rig/status.h"

#include <string>
#include <vector>

namespace eyehand::rig {

class JointPlayback {
 public:
  virtual ~JointPlayback() = default;
  // The joints it can show: the movable joints of its model that none of its own joint
  // groups drives. Valid once every component of the rig has been made.
  virtual std::vector<std::string> showable_joints() const = 0;
  // From now on the renderer and the ground truth put `joints` at `positions` (rad or m,
  // one per joint), as measured by the backend that drives them. kInvalidArgument naming
  // a joint that is not showable, a size mismatch or a value that is not finite.
  virtual Status show(const std::vector<std::string>& joints, const std::vector<double>& positions) = 0;
};

}  // namespace eyehand::rig
