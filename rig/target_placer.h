// Places the blue target LED (simulated backends only): the protocols put it where
// the hand would be at a known joint pair, so that errors in simulation are exact.
#pragma once

#include "rig/status.h"

#include <Eigen/Core>

#include <optional>

namespace eyehand::rig {

class TargetPlacer {
 public:
  virtual ~TargetPlacer() = default;
  // Shows the target at `world_position` (m, world frame) in every frame read from now on
  // (a frame of this tick already read is drawn again).
  // kInvalidArgument for a non-finite position.
  virtual Status place(const Eigen::Vector3d& world_position) = 0;
  // Removes the target from the scene.
  virtual Status hide() = 0;
  // Where the target is, or nothing when hidden.
  virtual std::optional<Eigen::Vector3d> position() const = 0;
};

}  // namespace eyehand::rig
