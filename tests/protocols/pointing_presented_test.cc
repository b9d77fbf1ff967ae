// Pointing data from presented balls, as on hardware: nothing but the cameras and the joint
// states is used. Live, on the simulated rig, a presenter (standing in for the operator)
// moves the ball through the simulator when asked; the collection never touches the target
// placer or the ground truth, which the test keeps to judge it. The same collection then
// runs on the recording of that run, a rig with neither, and decides exactly as it did live.
#include "tools/protocols/pointing_data.h"

#include "rig/load.h"
#include "tests/assets.h"
#include "tests/protocols/shipped_robot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

PointingCollectionConfig presented_config(int samples) {
  PointingCollectionConfig config;
  config.samples = samples;
  config.test_samples = 1;
  config.seed = 5;
  config.ball_source = BallSource::kPresented;
  config.cube = rig_ball_cube(rig::load_rig_config(test::kSimRig));  // where the default rig shows its balls
  return config;
}

TEST(PointingPresented, CollectsFromCamerasAndJointsAloneAndReplaysIdentically) {
  const fs::path dir = fs::temp_directory_path() / ("eyehand_pointing_presented_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const PointingTeacher teacher(test::shipped_robot(), test::shipped_teacher_config());
  const int samples = 5;

  PointingDataset live;
  std::vector<Eigen::Vector3d> shown;  // where the presenter put each sample's ball
  Eigen::Vector3d hand_truth_at_end;
  {
    auto rig = rig::open_rig(test::kSimRig, 5);
    rig->record_to(dir);
    rig->activate();
    PointingCollectionConfig config = presented_config(samples);
    std::mt19937_64 presenter_rng(99);
    int asked_centre = 0;
    config.ask_for_ball = [&](int n) {
      Eigen::Vector3d p = config.cube.centre();
      if (n < 0) {
        ++asked_centre;
      } else {
        // A new place, clearly away from the last one, as an operator would choose.
        const Eigen::Vector3d previous = shown.empty() ? config.cube.centre() : shown.back();
        do p = config.cube.draw(presenter_rng);
        while ((p - previous).norm() < 0.05);
        shown.push_back(p);
      }
      ASSERT_TRUE(rig->target_placer()->place(p));
    };
    live = collect_pointing_data(*rig, teacher, config, false);
    EXPECT_EQ(asked_centre, 1);
    ASSERT_TRUE(rig->ground_truth()->link_position(teacher.config().hand_link, hand_truth_at_end));
    rig->cleanup();
  }
  ASSERT_EQ(live.size(), samples);
  ASSERT_EQ(shown.size(), static_cast<std::size_t>(samples));
  EXPECT_EQ(live.info["ball_source"], "presented");
  EXPECT_FALSE(live.has_ball_truth());
  EXPECT_TRUE(live.ball_true.array().isNaN().all()) << "where a presented ball truly is, is not known";
  for (int i = 0; i < samples; ++i) {
    // Judged by the truth the collection never used: triangulated within 3 % of the depth
    // (camera pose by forward kinematics of the measured head), the arm driven there.
    const double depth = (shown[i] - teacher.head_centre()).norm();
    EXPECT_LT((live.ball_triangulated.row(i).transpose() - shown[i]).norm(), 0.03 * depth) << "sample " << i;
    EXPECT_LT((live.hand.row(i) - live.hand_fk.row(i)).norm(), 5e-3) << "sample " << i;
  }
  // The hand column is the forward kinematics of the measured joints; Bullet agrees.
  EXPECT_LT((live.hand.row(samples - 1).transpose() - hand_truth_at_end).norm(), 2e-3);
  EXPECT_EQ(live.hand.row(samples - 1).transpose(), teacher.hand_position(live.joints_measured.row(samples - 1).transpose()));

  auto replay = rig::open_rig(dir.string());
  replay->activate();
  ASSERT_EQ(replay->target_placer(), nullptr);
  ASSERT_EQ(replay->ground_truth(), nullptr);
  PointingCollectionConfig config = presented_config(samples);
  config.ball_source = BallSource::kPlaced;
  EXPECT_THAT([&] { collect_pointing_data(*replay, teacher, config, false); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("use ball_source presented")));
  config.ball_source = BallSource::kAuto;  // presented: the rig cannot place
  const PointingDataset replayed = collect_pointing_data(*replay, teacher, config, false);
  EXPECT_EQ(replayed.info["ball_source"], "presented");
  EXPECT_EQ(replayed.pixels, live.pixels);
  EXPECT_EQ(replayed.ball_triangulated, live.ball_triangulated);
  EXPECT_EQ(replayed.head_joints, live.head_joints);
  EXPECT_EQ(replayed.joints, live.joints);
  EXPECT_EQ(replayed.joints_measured, live.joints_measured);
  EXPECT_EQ(replayed.hand, live.hand);
  EXPECT_EQ(replayed.stamp_s, live.stamp_s);

  // Unknown truth survives the CSV as nan; nothing else may be nan.
  const fs::path out = dir.string() + "_data";
  fs::remove_all(out);
  write_pointing_data(out, live, {{"rig", test::kSimRig}});
  const PointingDataset read = read_pointing_data(out);
  EXPECT_TRUE(read.ball_true.array().isNaN().all());
  EXPECT_EQ(read.pixels, live.pixels);
  EXPECT_EQ(read.hand, live.hand);
  fs::remove_all(dir);
  fs::remove_all(out);
}

TEST(PointingPresented, NanOutsideTheTrueBallIsRejectedByColumn) {
  const fs::path dir = fs::temp_directory_path() / ("eyehand_pointing_nan_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  PointingDataset d;
  d.resize(2);
  for (Eigen::MatrixXd* m : {&d.pixels, &d.ball_triangulated, &d.head_joints, &d.fixation, &d.joints, &d.joints_measured,
                             &d.hand, &d.hand_fk})
    m->setConstant(0.5);
  d.ball_true.setConstant(std::nan(""));
  d.ik_error.setZero();
  d.stamp_s.setZero();
  d.drive_ticks.setOnes();
  d.test[1] = 1;
  write_pointing_data(dir, d, {});
  EXPECT_NO_THROW(read_pointing_data(dir));
  d.hand(1, 2) = std::nan("");
  write_pointing_data(dir, d, {});
  EXPECT_THAT([&] { read_pointing_data(dir); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr(":3: column hand_z: 'nan' is not a finite number")));
  fs::remove_all(dir);
}

TEST(PointingPresented, PresentationSettingsAreChecked) {
  PointingCollectionConfig config;
  config.presentation_still_ticks = 0;
  EXPECT_THAT([&] { config.validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("presentation_still_ticks = 0")));
  config = PointingCollectionConfig{};
  config.presentation_min_move_m = std::nan("");
  EXPECT_THAT([&] { config.validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("presentation_min_move_m")));
}

}  // namespace
}  // namespace eyehand::protocols
