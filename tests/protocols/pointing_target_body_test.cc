// The pointing experiment's ball as a real body (backends.sim.target: {body: true}): with
// collisions off nothing it touches changes, so the data set is the one of the marker
// ball, bit for bit; and the body is where the LED is drawn.
#include "tools/protocols/pointing_data.h"

#include "rig/load.h"
#include "rig/rig.h"
#include "tests/assets.h"
#include "tests/protocols/shipped_robot.h"
#include "tools/protocols/pointing_teacher.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace eyehand::protocols {
namespace {

// The default rig, its ball a body when `body`.
std::unique_ptr<rig::Rig> default_rig(bool body) {
  YAML::Node doc = YAML::LoadFile(test::kSimRig);
  if (body) doc["backends"]["sim"]["target"]["body"] = true;
  auto rig = std::make_unique<rig::Rig>(rig::parse_rig_config(rig::emit_yaml(doc), test::kSimRig,
                                                              std::filesystem::path(test::kSimRig).parent_path()));
  rig->activate();
  return rig;
}

PointingDataset collect_few(rig::Rig& rig, const PointingTeacher& teacher) {
  PointingCollectionConfig config;
  config.cube = rig_ball_cube(rig.config());
  config.samples = 4;
  config.test_samples = 1;
  config.seed = 5;
  return collect_pointing_data(rig, teacher, config, false);
}

TEST(PointingTargetBody, ABallThatIsABodyWithoutCollisionsGivesTheSameDataBitForBit) {
  const PointingTeacher teacher(test::shipped_robot(), test::shipped_teacher_config());
  const auto marker_rig = default_rig(false);
  const PointingDataset marker = collect_few(*marker_rig, teacher);
  const auto body_rig = default_rig(true);
  const PointingDataset body = collect_few(*body_rig, teacher);
  ASSERT_EQ(body.size(), marker.size());
  for (const auto& [a, b] : {std::pair{&marker.pixels, &body.pixels}, {&marker.ball_true, &body.ball_true},
                             {&marker.ball_triangulated, &body.ball_triangulated}, {&marker.joints, &body.joints},
                             {&marker.joints_measured, &body.joints_measured}, {&marker.hand, &body.hand}}) {
    EXPECT_TRUE(*a == *b) << "marker\n" << *a << "\nbody\n" << *b;
  }
  EXPECT_TRUE(marker.drive_ticks == body.drive_ticks);
  // The body stands where a ball is placed, and leaves when it is hidden.
  const Eigen::Vector3d placed(1.5, 0.1, 1.2);
  ASSERT_TRUE(body_rig->target_placer()->place(placed));
  Eigen::Vector3d at;
  ASSERT_TRUE(body_rig->ground_truth()->link_position("target", at));
  EXPECT_TRUE(at.isApprox(placed, 1e-12)) << at.transpose();
  ASSERT_TRUE(body_rig->target_placer()->hide());
  ASSERT_TRUE(body_rig->ground_truth()->link_position("target", at));
  EXPECT_LT(at.z(), -100.0);
  EXPECT_FALSE(marker_rig->ground_truth()->link_position("target", at));  // a marker is no body
}

}  // namespace
}  // namespace eyehand::protocols
