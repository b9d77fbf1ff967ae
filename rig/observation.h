// What a control loop sees once per tick.
#pragma once

#include "rig/joint_group.h"
#include "rig/status.h"
#include "rig/stereo_camera.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::rig {

struct GroupObservation {
  std::string name;       // "arm", "head", ...
  JointGroupState state;  // rad or m, in the group's spec order
  Status status;          // what read() returned
};

struct Observation {
  std::uint64_t tick = 0;  // Rig::step() calls before this observation
  bool has_frame = false;  // true when the rig has a camera and this tick's read gave a frame
  StereoFrame frame;       // left/right BGR, one stamp
  Status frame_status;     // what the camera's read() returned
  // Every joint group's state at the frame's time, in the rig's group order.
  std::vector<GroupObservation> joints;

  // Throws std::out_of_range naming the group and the rig's groups.
  const JointGroupState& joint_state(const std::string& group) const;
};

}  // namespace eyehand::rig
