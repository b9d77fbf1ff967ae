// Every fault the mock injects reaches the control loop as a Status or as visibly
// stale stamps and sequence numbers, never as a crash or silently changed data.
#include "tests/rig/rig_test_support.h"

#include <map>

namespace eyehand::rig::testing {
namespace {

struct TickResult {
  Status status;
  Observation obs;
};

// Runs the scripted loop for `ticks` ticks, keeping each tick's status and observation.
std::vector<TickResult> run_loop(const std::string& yaml, int ticks) {
  Rig rig(config_from_text(yaml));
  rig.activate();
  std::vector<TickResult> out;
  for (int t = 0; t < ticks; ++t) {
    write_script(rig, rig.tick());
    const Status step = rig.step();
    TickResult r;
    r.status = rig.observe(r.obs);
    if (!step) r.status = step;
    r.obs.frame.left = r.obs.frame.left.clone();
    out.push_back(std::move(r));
  }
  return out;
}

TEST(MockFaults, CleanRunIsAllOk) {
  for (const auto& r : run_loop(mock_rig_yaml(), 20)) EXPECT_TRUE(r.status) << r.status;
}

TEST(MockFaults, LatencyMakesJointStatesStale) {
  const auto run = run_loop(mock_rig_yaml("mock", "", "latency_ticks: 2"), 10);
  for (std::size_t t = 0; t < run.size(); ++t) {
    const auto& r = run[t];
    EXPECT_EQ(r.status.code(), StatusCode::kStale) << "tick " << t << ": " << r.status;
    EXPECT_NE(r.status.message().find("joint group 'arm'"), std::string::npos) << r.status;
    const auto& arm = r.obs.joint_state("arm");
    const std::int64_t lag = t + 1 >= 2 ? 2 : static_cast<std::int64_t>(t + 1);
    EXPECT_EQ(r.obs.frame.stamp.time_ns - arm.stamp.time_ns, lag * 40'000'000) << "tick " << t;
  }
}

TEST(MockFaults, NoiseChangesMeasuredPositionsOnlyAndIsSeeded) {
  const auto clean = run_loop(mock_rig_yaml(), 10);
  const auto noisy = run_loop(mock_rig_yaml("mock", "", "noise_stddev: 0.01"), 10);
  const auto again = run_loop(mock_rig_yaml("mock", "", "noise_stddev: 0.01"), 10);
  double sum_sq = 0;
  int n = 0;
  for (std::size_t t = 0; t < clean.size(); ++t) {
    EXPECT_TRUE(noisy[t].status) << noisy[t].status;
    const auto& a = clean[t].obs.joint_state("arm").position;
    const auto& b = noisy[t].obs.joint_state("arm").position;
    EXPECT_EQ(b, again[t].obs.joint_state("arm").position) << "same seed, same noise";
    for (std::size_t i = 0; i < a.size(); ++i, ++n) sum_sq += (a[i] - b[i]) * (a[i] - b[i]);
  }
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_GT(rms, 0.005);
  EXPECT_LT(rms, 0.02);
}

TEST(MockFaults, FrozenStateRepeatsItsSequenceAndIsReportedStale) {
  const auto run = run_loop(mock_rig_yaml("mock", "", "freeze_after_ticks: 3"), 8);
  for (std::size_t t = 0; t < run.size(); ++t) {
    const std::uint64_t tick = t + 1;
    const auto& arm = run[t].obs.joint_state("arm");
    if (tick <= 3) {
      EXPECT_TRUE(run[t].status) << run[t].status;
      EXPECT_EQ(arm.stamp.sequence, tick);
    } else {
      EXPECT_EQ(run[t].status.code(), StatusCode::kStale) << "tick " << tick;
      EXPECT_EQ(arm.stamp.sequence, 3u) << "the frozen sample repeats";
    }
  }
}

TEST(MockFaults, JointGroupFailsAfterNTicksWithDeviceError) {
  const auto run = run_loop(mock_rig_yaml("mock", "", "fail_after_ticks: 4"), 8);
  for (std::size_t t = 0; t < run.size(); ++t) {
    const std::uint64_t tick = t + 1;
    if (tick < 4) {
      EXPECT_TRUE(run[t].status) << run[t].status;
    } else {
      EXPECT_EQ(run[t].status.code(), StatusCode::kDeviceError) << "tick " << tick;
      EXPECT_NE(run[t].status.message().find("'arm'"), std::string::npos) << run[t].status;
    }
  }
  // Writes fail the same way, and the rig can be reset to a working state.
  Rig rig(config_from_text(mock_rig_yaml("mock", "", "fail_after_ticks: 1")));
  rig.activate();
  ASSERT_TRUE(rig.step());
  EXPECT_EQ(rig.arm().write(JointCommand::position(std::vector<double>(7, 0.0))).code(), StatusCode::kDeviceError);
  rig.cleanup();
  rig.configure();
  rig.activate();
  EXPECT_TRUE(rig.arm().write(JointCommand::position(std::vector<double>(7, 0.0))));
}

TEST(MockFaults, DroppedFramesAreNoData) {
  const auto run = run_loop(mock_rig_yaml("mock", "", "", "drop_every: 3"), 9);
  for (std::size_t t = 0; t < run.size(); ++t) {
    const std::uint64_t tick = t + 1;
    if (tick % 3 == 2) {
      EXPECT_EQ(run[t].status.code(), StatusCode::kNoData) << "tick " << tick;
      EXPECT_FALSE(run[t].obs.has_frame);
      EXPECT_TRUE(run[t].obs.joints[0].status) << "the joints are still read";
    } else {
      EXPECT_TRUE(run[t].status) << "tick " << tick << ": " << run[t].status;
    }
  }
}

TEST(MockFaults, RandomDropsFollowTheSeed) {
  const auto a = run_loop(mock_rig_yaml("mock", "", "", "drop_probability: 0.3"), 40);
  const auto b = run_loop(mock_rig_yaml("mock", "", "", "drop_probability: 0.3"), 40);
  int drops = 0;
  for (std::size_t t = 0; t < a.size(); ++t) {
    EXPECT_EQ(a[t].status.code(), b[t].status.code());
    drops += a[t].status.code() == StatusCode::kNoData;
  }
  EXPECT_GT(drops, 3);
  EXPECT_LT(drops, 25);
}

TEST(MockFaults, DuplicatedFramesRepeatTheSequenceAndAreStale) {
  const auto run = run_loop(mock_rig_yaml("mock", "", "", "duplicate_every: 4"), 8);
  for (std::size_t t = 0; t < run.size(); ++t) {
    const std::uint64_t tick = t + 1;
    if (tick % 4 == 3) {
      EXPECT_EQ(run[t].status.code(), StatusCode::kStale) << "tick " << tick;
      EXPECT_TRUE(run[t].obs.has_frame);
      EXPECT_EQ(run[t].obs.frame.stamp.sequence, run[t - 1].obs.frame.stamp.sequence);
      EXPECT_EQ(cv::norm(run[t].obs.frame.left, run[t - 1].obs.frame.left, cv::NORM_INF), 0.0);
    } else {
      EXPECT_TRUE(run[t].status) << "tick " << tick << ": " << run[t].status;
      EXPECT_EQ(run[t].obs.frame.stamp.sequence, tick);
    }
  }
}

TEST(MockFaults, CameraFailsAfterNTicks) {
  const auto run = run_loop(mock_rig_yaml("mock", "", "", "fail_after_ticks: 2"), 4);
  EXPECT_TRUE(run[0].status);
  for (std::size_t t = 1; t < run.size(); ++t) EXPECT_EQ(run[t].status.code(), StatusCode::kDeviceError);
}

TEST(MockFaults, PixelNoiseIsSeeded) {
  const auto a = run_loop(mock_rig_yaml("mock", "", "", "noise_stddev: 3.0"), 2);
  const auto b = run_loop(mock_rig_yaml("mock", "", "", "noise_stddev: 3.0"), 2);
  const auto clean = run_loop(mock_rig_yaml(), 2);
  EXPECT_EQ(cv::norm(a[1].obs.frame.left, b[1].obs.frame.left, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a[1].obs.frame.left, clean[1].obs.frame.left, cv::NORM_INF), 0.0);
}

TEST(MockFaults, BadFaultKeysAreConfigErrors) {
  EXPECT_THROW(
      {
        Rig rig(config_from_text(mock_rig_yaml("mock", "", "drop_every: 3")));  // a camera fault on a joint group
        rig.configure();
      },
      ConfigError);
  EXPECT_THROW(
      {
        Rig rig(config_from_text(mock_rig_yaml("mock", "", "latency_ticks: -1")));
        rig.configure();
      },
      ConfigError);
}

TEST(MockScene, HandDiscFollowsTheArm) {
  // The red disc's centroid moves when the shoulder joint moves.
  Rig rig(config_from_text(mock_rig_yaml()));
  rig.activate();
  auto red_centroid = [&](const cv::Mat& img) {
    double sx = 0, n = 0;
    for (int y = 0; y < img.rows; ++y) {
      for (int x = 0; x < img.cols; ++x) {
        const auto& p = img.at<cv::Vec3b>(y, x);
        if (p[2] > 200 && p[0] < 100) sx += x, ++n;
      }
    }
    return n > 0 ? sx / n : -1.0;
  };
  Observation obs;
  ASSERT_TRUE(rig.observe(obs));
  const double before = red_centroid(obs.frame.left);
  ASSERT_GT(before, 0) << "the hand LED is in view";
  std::vector<double> q = rig.arm().last_command();
  q[0] += 0.2;  // turn left: the hand moves left in the image
  ASSERT_TRUE(rig.arm().write(JointCommand::position(q)));
  for (int t = 0; t < 20; ++t) ASSERT_TRUE(rig.step());
  ASSERT_TRUE(rig.observe(obs));
  const double after = red_centroid(obs.frame.left);
  ASSERT_GT(after, 0);
  EXPECT_LT(after, before - 2.0);
}

}  // namespace
}  // namespace eyehand::rig::testing
