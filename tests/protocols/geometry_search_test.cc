// The rig geometry search: its exact-kinematics pixels are the simulator's (Bullet,
// renderer, detector), a placed head is where it was asked to be, stage-2 samples are
// those of the protocol's draws, parallel and serial searches agree, and an impossible
// geometry says why.
#include "model/kinematics.h"
#include "rig/load.h"
#include "tools/protocols/draws.h"
#include "tools/protocols/geometry_report.h"
#include "tools/protocols/hebbian_experiment.h"
#include "tools/protocols/geometry_search.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/tracking.h"
#include "tests/assets.h"
#include "tests/temp_dir.h"

#include "model/home_posture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <utility>

namespace eyehand::protocols {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Our robot's parts, as the default rig's roles name them (assets/rigs/sim.yaml).
GeometrySearchConfig small_config() {
  GeometrySearchConfig c;
  c.joints.joint0 = "arm_joint_2";
  c.joints.joint1 = "arm_joint_4";
  c.joints.pan_joint = "head_pan_joint";
  c.joints.tilt_joint = "head_tilt_joint";
  c.arm_joints = model::shipped_joint_groups().front().second;
  for (const auto& name : c.arm_joints) c.joints.home.push_back(model::home_position(name));
  c.head_mount = "head_post_joint";
  c.hand_link = "hand_led";
  c.optical_frame = "camera_optical_frame";
  c.left_frame = "camera_left_optical_frame";
  c.right_frame = "camera_right_optical_frame";
  c.train.origins = 6;
  c.train.samples_per_origin = 50;
  c.validation = c.train;
  c.validation.origins = 3;
  c.validation_seeds = {validation_seed(c.train.seed, 0)};
  c.sweep = false;
  return c;
}

TEST(GeometrySearch, TheHandEyeLoopHoldsTheRigFilesHome) {
  // The default rig, on the chosen geometry, holds arm_joint_5 at 0 (home:); the rig of
  // the head in front keeps the experiments' home, 90 deg.
  for (const auto& [file, joint_5] : {std::pair<std::string, double>{test::kSimRig, 0.0},
                                      {std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim_head_in_front.yaml", M_PI / 2}}) {
    rig::Rig rig(rig::rig_config_for(file));
    rig.activate();
    HandEyeLoop loop(rig, experiment_hand_eye_config());
    loop.tick();
    const std::vector<double>& command = rig.arm().last_command();
    ASSERT_EQ(command.size(), 7u) << file;
    EXPECT_EQ(command[4], joint_5) << file << ": arm_joint_5 from the rig file's home";
    EXPECT_EQ(command[2], M_PI / 2) << file << ": arm_joint_3 from the experiments' home";
    rig.cleanup();
  }
}

TEST(GeometrySearch, ExactPixelsAreWhereTheSimulatorSeesTheHandLed) {
  // The simulated rig follows the hand through several postures; every frame's detected
  // LED must be where the search's kinematics and pinhole put it for the measured joints,
  // with the joints the rig file holds (home:) held there too.
  auto rig = rig::open_rig(test::kSimRig);
  rig->activate();
  const GeometrySearchConfig config = small_config();
  HandEyeConfig hand_eye = experiment_hand_eye_config();
  HandEyeLoop loop(*rig, hand_eye);
  loop.search_target(false);
  loop.follow(vision::Led::kRed);
  const model::RobotModel& model = *rig->model();
  const rig::StereoSpec spec = rig->stereo().spec();
  int compared = 0;
  double worst = 0;
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(-30 * kDeg, 50 * kDeg), Eigen::Vector2d(0, 70 * kDeg),
                                   Eigen::Vector2d(25 * kDeg, 90 * kDeg)}) {
    loop.command_arm(q);
    for (int t = 0; t < 60; ++t) {
      const TickView view = loop.tick();
      if (t < 20 || !view.status || !view.red.seen_by_both()) continue;
      const auto [left, right] = hand_pixels(model, spec, config, rig->config().home, view.arm, view.head);
      worst = std::max({worst, (left - view.red.left.pixel).norm(), (right - view.red.right.pixel).norm()});
      ++compared;
    }
  }
  rig->cleanup();
  EXPECT_GT(compared, 100);
  EXPECT_LT(worst, 0.25) << "px between the detected LED and its exact projection";
}

TEST(GeometrySearch, APlacedHeadHasItsCentreAndFacesTheWayAsked) {
  const model::RobotModel model = model::load_urdf(test::kRigUrdf);
  const Eigen::Vector3d head(1.4, -0.6, 1.8);
  const double yaw = 2.0;
  const model::Kinematics k(std::make_shared<model::RobotModel>(place_head(model, "head_post_joint", "camera_optical_frame", head, yaw)));
  const auto poses = k.link_poses(Eigen::VectorXd::Zero(k.dof()));
  const Eigen::Isometry3d optical = poses[model.link_index("camera_optical_frame")];
  EXPECT_LT((optical.translation() - head).norm(), 1e-12);
  // The rig's unchanged camera looks along the post's own x axis at pan = tilt = 0: the
  // line of sight is now yaw from world x, level.
  const Eigen::Vector3d sight = optical.linear().col(2);
  EXPECT_NEAR(std::atan2(sight.y(), sight.x()), yaw, 1e-8);  // the URDF's rpy has 9 digits
  EXPECT_NEAR(sight.z(), 0.0, 1e-8);
  // And the arm did not move.
  const model::Kinematics k0(std::make_shared<model::RobotModel>(model));
  const int palm = model.link_index("gripper_palm");
  EXPECT_LT((k0.link_poses(Eigen::VectorXd::Zero(k0.dof()))[palm].translation() - poses[palm].translation()).norm(), 1e-12);
}

TEST(GeometrySearch, SamplesFollowTheProtocolsDrawsAndFixateEachOrigin) {
  const model::RobotModel model = model::load_urdf(test::kRigUrdf);
  const rig::StereoSpec spec;
  const GeometrySearchConfig config = small_config();
  GeometryCandidate own;
  own.head = {1.0, 1.0, 1.55};
  own.yaw = -2.26892803;
  const GeometrySamples g = geometry_samples(model, spec, own, config.train, config);
  ASSERT_TRUE(g.problem.empty()) << g.problem;
  ASSERT_EQ(g.samples.size(), config.train.origins * config.train.samples_per_origin);
  // The origins are collect_stage2's: the same generator and seed.
  std::mt19937_64 rng(config.train.seed);
  for (int o = 0; o < config.train.origins; ++o)
    EXPECT_EQ(g.samples.origins[o], uniform_in_box(config.train.lower, config.train.upper, rng));
  // Each origin's joint changes are the protocol's bounded random walk, one step a sample
  // (the arm is where it was commanded: no servo here), and the head holds still.
  for (int o = 0; o < config.train.origins; ++o) {
    Stage2Motion motion(config.train.motion, g.samples.origins[o], config.train.lower, config.train.upper,
                        config.train.seed + 1000 + o);
    for (int t = 0; t < config.train.samples_per_origin; ++t) {
      const int row = o * config.train.samples_per_origin + t;
      ASSERT_EQ(g.samples.group[row], o);
      const Eigen::Vector2d change = motion.next() - g.samples.origins[o];
      EXPECT_EQ(Eigen::Vector2d(g.samples.motor.row(row).transpose()), change) << "origin " << o << " tick " << t;
      EXPECT_LE(change.cwiseAbs().maxCoeff(), config.train.motion.max_offset + 1e-12);
    }
  }
}

TEST(GeometrySearch, ParallelAndSerialSearchesGiveTheSameResults) {
  const model::RobotModel model = model::load_urdf(test::kRigUrdf);
  GeometrySearchConfig config = small_config();
  config.sweep = true;
  config.sweep_options.block_length = 50;  // 6 x 50 samples: two blocks per fold
  config.sweep_options.grid.sigma = {0.05, 0.075};
  config.sweep_options.grid.eta = {0.03};
  config.sweep_options.grid.training_weight = {10.0};
  for (double x : {0.6, 1.4}) config.candidates.push_back({Eigen::Vector3d(x, 1.2, 1.6), NAN, {}});
  config.candidates.push_back({Eigen::Vector3d(1.0, 1.4, 1.6), NAN, {{"arm_joint_5", 0.0}}});
  const auto serial = search_geometry(model, rig::StereoSpec{}, config);
  config.jobs = 3;
  const auto parallel = search_geometry(model, rig::StereoSpec{}, config);
  ASSERT_EQ(serial.size(), parallel.size());
  for (std::size_t i = 0; i < serial.size(); ++i) {
    EXPECT_TRUE(serial[i].usable()) << serial[i].problem;
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(std::memcmp(&serial[i].rmse[j], &parallel[i].rmse[j], sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&serial[i].floor[j], &parallel[i].floor[j], sizeof(double)), 0);
      // The network cannot be far below the single map's floor it shares the inputs of.
      EXPECT_GT(serial[i].rmse[j], 0.5 * serial[i].floor[j]);
    }
  }
}

TEST(GeometrySearch, AnImpossibleGeometrySaysWhyAndBadInputNamesTheField) {
  const model::RobotModel model = model::load_urdf(test::kRigUrdf);
  GeometrySearchConfig config = small_config();
  // The head high above the arm: fixating the hand needs a tilt beyond +-60 deg.
  config.candidates.push_back({Eigen::Vector3d(0.8, 0.0, 3.2), NAN, {}});
  config.candidates.push_back({Eigen::Vector3d(1.0, 1.0, 1.6), NAN, {}});
  config.candidates.push_back({Eigen::Vector3d(0.3, 0.2, 1.6), NAN, {}});  // above the table
  const auto results = search_geometry(model, rig::StereoSpec{}, config);
  EXPECT_NE(results[2].problem.find("stands on the table"), std::string::npos) << results[2].problem;
  EXPECT_FALSE(results[0].usable());
  EXPECT_NE(results[0].problem.find("cannot fixate"), std::string::npos) << results[0].problem;
  EXPECT_TRUE(results[1].usable()) << results[1].problem;
  EXPECT_TRUE(std::isinf(paper_ratio(results[0])));
  EXPECT_EQ(rank_geometries(results).front(), 1);

  GeometrySearchConfig bad = small_config();
  bad.candidates.push_back({Eigen::Vector3d(1, 1, 1.6), NAN, {{"no_such_joint", 0.0}}});
  try {
    search_geometry(model, rig::StereoSpec{}, bad);
    FAIL() << "an unknown held joint must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_joint"), std::string::npos) << e.what();
  }
  bad.candidates = {};
  EXPECT_THROW(search_geometry(model, rig::StereoSpec{}, bad), std::invalid_argument);
  bad.candidates.push_back({Eigen::Vector3d(NAN, 1, 1.6), NAN, {}});
  EXPECT_THROW(search_geometry(model, rig::StereoSpec{}, bad), std::invalid_argument);
}

TEST(GeometrySearch, ASelectionNeverScoresOnATestDraw) {
  // The search chooses the rig's geometry: scored on reproduce's stage-2 test set (the
  // draws of a reported row) it would be selected on the test. Refused before any work,
  // naming the selection.
  const model::RobotModel model = model::load_urdf(test::kRigUrdf);
  GeometrySearchConfig config = small_config();
  config.candidates.push_back({Eigen::Vector3d(1.0, 1.4, 1.6), NAN, {}});
  HebbianExperimentConfig reproduce = HebbianExperimentConfig::full();
  reproduce.stage2.seed = 1 + 1;  // reproduce --seed 1
  for (const std::uint64_t seed : {stage2_test_protocol(reproduce).seed, stage2_paper_test_protocol(reproduce).seed,
                                   test_seed(config.train.seed, TestDraw::stage2)}) {
    GeometrySearchConfig bad = config;
    bad.validation_seeds.push_back(seed);  // one test draw among validation ones is enough
    try {
      search_geometry(model, rig::StereoSpec{}, bad);
      FAIL() << "a test draw must be refused: " << seed;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("geometry search"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("test draw"), std::string::npos) << e.what();
    }
  }
  // The old way, the training seed + 7919, is a training seed, not a validation draw: refused too.
  GeometrySearchConfig old = config;
  old.validation_seeds = {config.train.seed + 7919};
  EXPECT_THROW(search_geometry(model, rig::StereoSpec{}, old), std::invalid_argument);
  old.validation_seeds = {};
  EXPECT_THROW(search_geometry(model, rig::StereoSpec{}, old), std::invalid_argument);
}

TEST(GeometrySearch, TiesWithinOneStandardErrorGoToTheLowestWorstSeed) {
  auto result = [](std::vector<double> scores) {
    GeometryResult r;
    r.score_per_seed = std::move(scores);
    return r;
  };
  GeometryResult unusable = result({0.1, 0.1, 0.1});
  unusable.problem = "the head's post stands on the table";
  // Means 1.00 (sd 0.1, se 0.0577), 1.03, 1.10; #2 is within one se of the best and has
  // the lower worst seed (1.05 against 1.10), #3 is not tied.
  const std::vector<GeometryResult> results{result({1.5, 1.6, 1.4}), result({0.9, 1.0, 1.1}),
                                            result({1.01, 1.03, 1.05}), result({1.1, 1.1, 1.1}), unusable};
  EXPECT_NEAR(paper_ratio(results[1]), 1.0, 1e-12);
  EXPECT_NEAR(score_sd(results[1]), 0.1, 1e-12);
  EXPECT_NEAR(worst_score(results[2]), 1.05, 1e-12);
  EXPECT_TRUE(std::isinf(paper_ratio(results[4])));
  const GeometryChoice c = choose_geometry(results);
  EXPECT_EQ(c.best, 1);
  EXPECT_NEAR(c.tie_limit, 1.0 + 0.1 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(c.tied, (std::vector<int>{2, 1}));
  EXPECT_EQ(c.picked, 2);
  EXPECT_EQ(c.preference, (std::vector<int>{2, 1, 3, 0}));
  // The renderer's check: the first in the rule's order that passed.
  EXPECT_EQ(chosen_geometry(c, {{0, 10, 10}, {2, 10, 5}, {1, 10, 10}}), 1);
  EXPECT_EQ(chosen_geometry(c, {{2, 10, 10}, {1, 10, 10}}), 2);
  EXPECT_EQ(chosen_geometry(c, {{4, 10, 10}}), -1);
}

TEST(GeometrySearch, TheReportHasEveryCandidateAndTheRigsOwnRow) {
  const model::RobotModel model = model::load_urdf(test::kRigUrdf);
  GeometrySearchConfig config = small_config();
  config.candidates.push_back({Eigen::Vector3d(1.0, 1.0, 1.55), -2.26892803, {}});
  config.candidates.push_back({Eigen::Vector3d(1.4, 1.4, 1.6), NAN, {{"arm_joint_5", 0.0}}});
  const auto results = search_geometry(model, rig::StereoSpec{}, config);
  testing::TempDir dir("geometry_report");
  write_geometry_report(dir.path(), config, results, {{0, 10, 9, 1.5, 1.2}});
  std::ifstream csv(dir.path() / "candidates.csv");
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 1 + static_cast<int>(results.size()));
  std::ifstream md(dir.path() / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## This rig"), std::string::npos);
  EXPECT_NE(text.find("| 0 | (1.00, 1.00, 1.55) | home |"), std::string::npos) << text;
  EXPECT_NE(text.find("## Checked in the renderer"), std::string::npos);
  EXPECT_NE(text.find("## Tied within the seeds' noise"), std::string::npos) << text;
  EXPECT_NE(text.find(kGeometryTieRule), std::string::npos);
  std::ifstream metrics(dir.path() / "metrics.json");
  const std::string json((std::istreambuf_iterator<char>(metrics)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"rule_pick\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"validation_seeds\""), std::string::npos) << json;
  EXPECT_TRUE(std::filesystem::file_size(dir.path() / "geometry.png") > 1000);
}

}  // namespace
}  // namespace eyehand::protocols
