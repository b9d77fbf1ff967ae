// What the viewer page may ask of whatever drives the rig. The HTTP threads call it; an
// implementation carries each request over to the one thread that drives the rig and
// returns the rig's answer.
#pragma once

#include "rig/status.h"

#include <cstdint>
#include <string>

namespace eyehand::serve {

class ViewerControl {
 public:
  virtual ~ViewerControl() = default;
  // Sets one joint's target (rad or m), the group's other joints keeping theirs. The rig
  // checks it as any command (rig/joint_group.h: limits clamp, step limits apply).
  virtual rig::Status command_joint(const std::string& group, const std::string& joint, double position) = 0;
  // The rig's emergency stop (rig/rig.h), within the tick; resume() clears it, every joint
  // holding where it is.
  virtual rig::Status emergency_stop(const std::string& reason) = 0;
  virtual rig::Status resume() = 0;
  // Playback of a recording: run or pause, and go to a tick (0 .. the last).
  virtual rig::Status play(bool playing) = 0;
  virtual rig::Status seek(std::uint64_t tick) = 0;
};

}  // namespace eyehand::serve
