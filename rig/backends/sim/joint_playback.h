// Hardware in the loop on the simulated rig (rig/joint_playback.h): the joints of the model
// that another backend drives are drawn, and reported by the ground truth, where that
// backend measured them. Their links are placed by the model's kinematics from the physics'
// own joints and the shown ones; the physics' copy of those links is servoed towards the
// shown positions, so that what the simulated parts may touch is near the real links, but
// nothing of it is read back.
#pragma once

#include "rig/backends/sim/sim_world.h"
#include "rig/joint_playback.h"

#include "model/kinematics.h"

#include <memory>

namespace eyehand::rig::simb {

class SimJointPlayback final : public JointPlayback {
 public:
  explicit SimJointPlayback(SimShared& shared);
  std::vector<std::string> showable_joints() const override;
  Status show(const std::vector<std::string>& joints, const std::vector<double>& positions) override;

 private:
  SimShared& shared_;
};

// The world pose of every link (model order) with the shown joints at their shown positions
// and the others where the physics has them: SimShared::link_poses() when joints are shown.
std::vector<Eigen::Isometry3d> link_poses_showing(SimShared& shared);

}  // namespace eyehand::rig::simb
