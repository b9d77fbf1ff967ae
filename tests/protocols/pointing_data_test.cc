// The pointing data collection on the simulated rig (real Bullet physics and EGL rendering):
// finite, consistent rows, the same data from the same seed, and a CSV round trip.
#include "tools/protocols/pointing_data.h"

#include "rig/load.h"
#include "tools/protocols/pointing_experiment.h"
#include "tests/assets.h"
#include "tests/protocols/shipped_robot.h"
#include "vision/stereo_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

PointingDataset collect(const PointingTeacher& teacher, int samples, std::uint64_t seed,
                        const std::function<void(PointingCollectionConfig&)>& change = {},
                        rig::StereoSpec* stereo = nullptr) {
  auto rig = rig::open_rig(test::kSimRig, seed);
  rig->activate();
  PointingCollectionConfig config;
  config.cube = rig_ball_cube(rig->config());
  config.samples = samples;
  config.test_samples = std::max(1, samples / 5);
  config.seed = seed;
  if (change) change(config);
  PointingDataset d = collect_pointing_data(*rig, teacher, config, false);
  if (stereo) *stereo = rig->stereo().spec();
  rig->deactivate();
  return d;
}

class PointingDataTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    teacher_ = new PointingTeacher(test::shipped_robot(), test::shipped_teacher_config());
    data_ = new PointingDataset(collect(*teacher_, 40, 3));
  }
  static void TearDownTestSuite() {
    delete data_;
    delete teacher_;
    data_ = nullptr;
    teacher_ = nullptr;
  }
  static PointingTeacher* teacher_;
  static PointingDataset* data_;
};
PointingTeacher* PointingDataTest::teacher_ = nullptr;
PointingDataset* PointingDataTest::data_ = nullptr;

TEST_F(PointingDataTest, RowsAreFiniteAndConsistent) {
  const PointingDataset& d = *data_;
  const PointingTeacher& t = *teacher_;
  ASSERT_EQ(d.size(), 40);
  EXPECT_EQ(d.test_rows().size(), 8u);
  // The default rig places its own cube, where the pointing arm hides no ball from the head.
  const BallCube cube = rig_ball_cube(rig::load_rig_config(test::kSimRig));
  ASSERT_NE(cube.lo, BallCube{}.lo);
  for (int i = 0; i < d.size(); ++i) {
    for (const Eigen::MatrixXd* m : {&d.pixels, &d.ball_true, &d.ball_triangulated, &d.head_joints, &d.fixation, &d.joints,
                                     &d.joints_measured, &d.hand, &d.hand_fk})
      EXPECT_TRUE(m->row(i).allFinite()) << "row " << i;
    const Eigen::Vector3d ball = d.ball_true.row(i).transpose(), tri = d.ball_triangulated.row(i).transpose();
    EXPECT_EQ(cube.distance_from(ball), 0.0);
    // Pixels inside the 640 x 480 images, left eye to the right of the right eye's (positive disparity).
    EXPECT_GT(d.pixels(i, 0), d.pixels(i, 2));
    for (int c = 0; c < 4; ++c) EXPECT_GT(d.pixels(i, c), 0.0);
    EXPECT_LT(d.pixels(i, 0), 640.0);
    EXPECT_LT(d.pixels(i, 1), 480.0);
    // Triangulated within 3 % of the depth.
    const double depth = (ball - t.head_centre()).norm();
    EXPECT_LT((tri - ball).norm(), 0.03 * depth) << "row " << i;
    // The teacher's posture is the IK solution for the triangulated ball, its hand the FK of it.
    const TeacherSolution s = t.solve(tri);
    EXPECT_LT((s.joints - d.joints.row(i).transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((t.hand_position(d.joints.row(i).transpose()) - d.hand_fk.row(i).transpose()).norm(), 1e-12);
    // The arm was driven there: the measured hand within 5 mm of it, pointing at the ball.
    EXPECT_LT((d.hand.row(i) - d.hand_fk.row(i)).norm(), 5e-3) << "row " << i;
    EXPECT_LT(angle_at(t.shoulder(), d.hand.row(i).transpose(), ball), 1.0 * M_PI / 180.0) << "row " << i;
    // The fixation column is the fixating posture of the triangulated ball; the head held still.
    EXPECT_LT((d.fixation.row(i).transpose() - t.fixating_head_posture(tri)).norm(), 1e-12);
    EXPECT_NEAR(d.head_joints(i, 0), d.head_joints(0, 0), 1e-3);
    EXPECT_NEAR(d.head_joints(i, 1), d.head_joints(0, 1), 1e-3);
  }
  EXPECT_EQ(d.info["redraws_not_seen"].get<long>(), 0);
}

TEST_F(PointingDataTest, SameSeedSameData) {
  const PointingDataset a = collect(*teacher_, 8, 11), b = collect(*teacher_, 8, 11);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(a.ball_true, b.ball_true);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.hand, b.hand);
  EXPECT_EQ(a.test, b.test);
  EXPECT_NE(a.ball_true, data_->ball_true.topRows(8));  // another seed, other balls
}

// Detection noise moves the recorded pixels by seeded draws of the asked size and nothing
// else of the collection's randomness (the balls, the split). The teacher triangulates those
// very pixels, or with teacher_own_detection a detection of its own: checked against the
// triangulation of the recorded pixels at the camera pose of the measured head.
TEST_F(PointingDataTest, DetectionNoiseIsSharedWithTheTeacherOrDrawnApart) {
  const PointingTeacher& t = *teacher_;
  rig::StereoSpec spec;
  const PointingDataset clean = collect(t, 12, 11, {}, &spec);
  const PointingDataset shared = collect(t, 12, 11, [](PointingCollectionConfig& c) { c.detection_noise_px = 1.0; });
  const PointingDataset own = collect(t, 12, 11, [](PointingCollectionConfig& c) {
    c.detection_noise_px = 1.0;
    c.teacher_own_detection = true;
  });
  EXPECT_EQ(shared.ball_true, clean.ball_true);
  EXPECT_EQ(own.ball_true, clean.ball_true);
  EXPECT_EQ(shared.test, clean.test);
  EXPECT_EQ(shared.info["detection_noise_px"], 1.0);
  EXPECT_EQ(own.info["teacher_own_detection"], true);
  // The recorded noise: the same draws in both modes, zero-mean, about 1 px (48 draws).
  EXPECT_EQ(own.pixels, shared.pixels);
  const Eigen::ArrayXXd noise = (shared.pixels - clean.pixels).array();
  EXPECT_LT(std::abs(noise.mean()), 0.4);
  const double rms = std::sqrt(noise.square().mean());
  EXPECT_GT(rms, 0.7);
  EXPECT_LT(rms, 1.3);
  const vision::StereoGeometry& geometry = spec;
  double own_apart = 0;
  for (int i = 0; i < shared.size(); ++i) {
    const Eigen::RowVectorXd px = shared.pixels.row(i);
    const vision::StereoPoint p = vision::triangulate(geometry, {px[0], px[1]}, {px[2], px[3]});
    ASSERT_TRUE(p.valid()) << "row " << i;
    const Eigen::Vector3d of_pixels = t.camera_pose(shared.head_joints(i, 0), shared.head_joints(i, 1)) * p.position_m;
    EXPECT_LT((of_pixels - shared.ball_triangulated.row(i).transpose()).norm(), 1e-4) << "row " << i;
    own_apart += (of_pixels - own.ball_triangulated.row(i).transpose()).norm() / own.size();
    // The teacher's posture still follows its own ball.
    EXPECT_LT((t.solve(own.ball_triangulated.row(i).transpose()).joints - own.joints.row(i).transpose()).cwiseAbs().maxCoeff(), 1e-12);
  }
  // Two independent 1 px detections of a ball about 1.5 m away differ by centimetres in depth.
  EXPECT_GT(own_apart, 0.01);
}

TEST(PointingCollectionConfig, NamesABadDetectionNoise) {
  for (const double bad : {-0.5, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    PointingCollectionConfig c;
    c.detection_noise_px = bad;
    try {
      c.validate();
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("detection_noise_px"), std::string::npos) << e.what();
    }
  }
  PointingCollectionConfig own;
  own.teacher_own_detection = true;
  EXPECT_THROW(own.validate(), std::invalid_argument);
  own.detection_noise_px = 0.5;
  EXPECT_NO_THROW(own.validate());
}

TEST_F(PointingDataTest, CsvRoundTripAndIncompleteManifest) {
  const fs::path dir = fs::temp_directory_path() / ("eyehand_pointing_data_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_pointing_data(dir, *data_, {{"rig", test::kSimRig}});
  const PointingDataset r = read_pointing_data(dir);
  EXPECT_EQ(r.pixels, data_->pixels);
  EXPECT_EQ(r.ball_triangulated, data_->ball_triangulated);
  EXPECT_EQ(r.joints, data_->joints);
  EXPECT_EQ(r.hand, data_->hand);
  EXPECT_EQ(r.test, data_->test);
  std::ifstream in(dir / "manifest.json");
  const auto manifest = nlohmann::ordered_json::parse(in);
  EXPECT_EQ(manifest.back(), true);  // "complete" is the last key
  EXPECT_EQ(manifest["samples"], 40);
  {
    std::ofstream out(dir / "manifest.json");
    out << "{\"samples\": 40}";
  }
  EXPECT_THROW(read_pointing_data(dir), std::runtime_error);
  fs::remove_all(dir);
}

TEST_F(PointingDataTest, ExperimentFillsEveryMetric) {
  PointingExperimentConfig config = PointingExperimentConfig::quick();
  config.restarts = 1;
  config.progress = false;
  config.mlp.max_epochs = 200;
  config.hebbian_sigmas = {0.07};
  config.hebbian_epochs = {1};
  config.hebbian_validation = 8;
  const PointingResults r = run_pointing_experiment(*data_, *teacher_, config);
  for (const char* name : {"mlp", "elm", "src", "hebbian"})
    for (const char* split : {"train", "test"})
      for (const char* measure : {"hand", "pointing"})
        for (const char* stat : {"mean", "var"}) {
          const auto& v = r.metrics["table1"][name][split][measure][stat];
          ASSERT_TRUE(v.is_number()) << name << split << measure << stat;
          EXPECT_TRUE(std::isfinite(v.get<double>()));
          EXPECT_GE(v.get<double>(), 0.0);
        }
  for (const char* key : {"joints", "hand", "ball"}) EXPECT_TRUE(r.metrics["table2"]["pixels"][key]["test"]["mean"].is_number());
  for (const char* key : {"joints", "hand"}) EXPECT_TRUE(r.metrics["table2"]["coords"][key]["train"]["var"].is_number());
  EXPECT_FALSE(r.metrics["table2"]["coords"].contains("ball"));
  // The depth block, recomputed from the predictions: pixels -> ball against the true ball.
  const auto& depth = r.metrics["depth"]["test"];
  const std::vector<int> test = data_->test_rows();
  double vs_true = 0, tri_vs_true = 0;
  for (std::size_t i = 0; i < test.size(); ++i) {
    vs_true += (r.table2.at("pixels.ball").test_output.row(static_cast<Eigen::Index>(i)) - data_->ball_true.row(test[i])).norm();
    tri_vs_true += (data_->ball_triangulated.row(test[i]) - data_->ball_true.row(test[i])).norm();
  }
  EXPECT_NEAR(depth["pixels_ball_vs_true_cm"].get<double>(), 100 * vs_true / test.size(), 1e-9);
  EXPECT_NEAR(depth["triangulation_vs_true_cm"].get<double>(), 100 * tri_vs_true / test.size(), 1e-9);
  EXPECT_LE(depth["pixels_ball_depth_cm"].get<double>(), r.metrics["table2"]["pixels"]["ball"]["test"]["mean"].get<double>() + 1e-9)
      << "the depth part of an error is at most the whole";
  // Table 2's pixels -> joints is Table 1's reservoir.
  EXPECT_EQ(r.metrics["table2"]["pixels"]["joints"]["test"]["mean"], r.metrics["table1"]["src"]["test"]["hand"]["mean"]);
}

}  // namespace
}  // namespace eyehand::protocols
