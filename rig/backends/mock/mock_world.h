// What the mock's components share: simulated time and a toy kinematic model
// (a planar two-link arm on a table, a pan-tilt head with parallel stereo eyes) so
// that the synthetic camera sees the hand move when the arm joints move.
#pragma once

#include "rig/ground_truth.h"
#include "rig/params.h"
#include "rig/target_placer.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::rig::mock {

struct WorldOptions {
  Eigen::Vector3d shoulder{0.25, 0.0, 0.80};  // m, world: x forward, y left, z up
  double upper_arm = 0.30;                    // m, shoulder to elbow
  double forearm = 0.30;                      // m, elbow to hand LED
  Eigen::Vector3d head{-0.20, 0.0, 1.25};     // m, midpoint of the eyes
  double baseline = 0.12;                     // m
  int shoulder_joint = 0;                     // arm joint indices driving the planar arm
  int elbow_joint = 1;
  static WorldOptions read(const Params& p);
};

// Head angles as on the simulated rig: positive pan turns the line of sight left
// (about world z), positive tilt raises it.
struct MockWorld {
  WorldOptions options;
  std::int64_t time_ns = 0;
  std::int64_t host_time_ns = 0;  // host steady clock at the last step, for a camera on that clock
  std::uint64_t ticks = 0;
  std::vector<double> arm{0.0, 0.0};   // latest true positions of the arm (rad)
  std::vector<double> head{0.0, -0.55};  // pan, tilt (rad)
  std::optional<Eigen::Vector3d> target;
  std::uint64_t scene_version = 0;  // bumped when the target moves: cached frames are redrawn

  Eigen::Vector3d hand_position() const;
  // Optical frame of an eye (z forward, x right, y down): side -1 left, +1 right, 0 centre.
  Eigen::Isometry3d eye_pose(int side) const;
};

class MockTargetPlacer : public TargetPlacer {
 public:
  explicit MockTargetPlacer(MockWorld& world) : world_(world) {}
  Status place(const Eigen::Vector3d& p) override;
  Status hide() override {
    world_.target.reset();
    ++world_.scene_version;
    return Status::ok();
  }
  std::optional<Eigen::Vector3d> position() const override { return world_.target; }

 private:
  MockWorld& world_;
};

class MockGroundTruth : public GroundTruth {
 public:
  explicit MockGroundTruth(const MockWorld& world) : world_(world) {}
  Status link_pose(const std::string& link, Eigen::Isometry3d& world_T_link) const override;
  std::vector<std::string> link_names() const override;

 private:
  const MockWorld& world_;
};

}  // namespace eyehand::rig::mock
