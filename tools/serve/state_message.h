// The state message the viewer page receives every tick (server-sent events): the tick and
// its time, every joint group's measured positions beside its commands, the links' world
// poses, the LEDs found in each eye with the fixation point, and what drives the rig.
#pragma once

#include "rig/observation.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::rig {
class Rig;
}

namespace eyehand::serve {

// What is drawn over one eye's image (px, (0, 0) the centre of the top-left pixel).
struct EyeMarks {
  std::optional<Eigen::Vector2d> red, blue;  // the hand and target LEDs, when seen
  Eigen::Vector2d fixation{0, 0};            // where a fixated point lies: the principal point
};

struct StateExtras {
  EyeMarks left, right;
  std::optional<double> fixation_error_px;  // the followed LED's, when a protocol follows one
  std::string status = "ok";                // the last step / observation, "<code>: <message>"
  std::string activity;                     // what drives the rig ("train: stage 1 ..."), may be ""
  // A recording played back: where, how far it goes, and whether it moves on by itself.
  bool playback = false;
  bool playing = false;
  std::uint64_t last_tick = 0;
};

// JSON text: {"tick", "time", "groups": [{"name", "position", "command", "goal", "status"}]
// (no command or goal when a recording plays back),
// "links": [[x, y, z, qx, qy, qz, qw], ...], "objects": [...], "marks": {"left": {...},
// "right": {...}}, "status", "stopped", "activity", "playback": {...}}. Reads the commands
// from `rig`'s joint groups (on the thread that drives the rig). `links` in model order,
// `objects` in the scene's (viewer_scene.h); either may be empty.
std::string state_message(rig::Rig& rig, const rig::Observation& observation,
                          const std::vector<Eigen::Isometry3d>& links, const std::vector<Eigen::Isometry3d>& objects,
                          const StateExtras& extras);

}  // namespace eyehand::serve
