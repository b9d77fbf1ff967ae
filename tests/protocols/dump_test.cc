// Image dumps: the files the format promises, and a dump of a replay equals the dump
// of the live run it recorded (PNG bytes compared through their hashes).
#include "tests/rig/backend_cases.h"

#include "tools/protocols/dump.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <iterator>

namespace eyehand::rig::testing {
namespace {
using protocols::DumpOptions;
using protocols::DumpSummary;
using protocols::run_dump;
using protocols::write_scripted_motion;

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::uint64_t file_hash(const std::filesystem::path& p) {
  const std::string s = read_all(p);
  return fnv1a64(s.data(), s.size());
}

// Dumps live with recording, then dumps the replay; compares every image.
void expect_replay_dump_identical(const RigConfig& live_config, int frames, int every) {
  TempDir tmp("dump");
  const auto live_out = tmp.path() / "live", rec = tmp.path() / "rec", replay_out = tmp.path() / "replay";
  DumpOptions options;
  options.frames = frames;
  options.every = every;
  {
    Rig rig(live_config);
    rig.record_to(rec);
    options.out_dir = live_out;
    const DumpSummary s = run_dump(rig, options);
    EXPECT_EQ(s.frames_written, frames);
    EXPECT_EQ(s.ticks, static_cast<std::uint64_t>((frames - 1) * every));
    EXPECT_TRUE(s.problems.empty()) << s.problems.front();
    rig.cleanup();
  }
  {
    auto rig = open_rig(rec.string());
    options.out_dir = replay_out;
    options.rig_arg = rec.string();
    const DumpSummary s = run_dump(*rig, options);
    EXPECT_EQ(s.frames_written, frames);
    EXPECT_FALSE(s.ended_early);
  }
  for (int i = 0; i < frames; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    for (const char* eye : {"left", "right"}) {
      ASSERT_TRUE(std::filesystem::exists(live_out / eye / name)) << eye << "/" << name;
      EXPECT_EQ(file_hash(live_out / eye / name), file_hash(replay_out / eye / name)) << eye << "/" << name;
    }
  }
  EXPECT_EQ(read_all(live_out / "frames.csv"), read_all(replay_out / "frames.csv"));
}

TEST(Dump, MockReplayGivesTheSameFrames) { expect_replay_dump_identical(config_from_text(mock_rig_yaml()), 12, 2); }

TEST(Dump, SimReplayGivesTheSameFrames) { expect_replay_dump_identical(config_from_text(sim_rig_yaml()), 6, 3); }

TEST(Dump, WritesTheDocumentedFiles) {
  TempDir tmp("dump_files");
  Rig rig(config_from_text(mock_rig_yaml()));
  DumpOptions options;
  options.out_dir = tmp.path() / "out";
  options.frames = 5;
  options.version = "test";
  options.rig_arg = std::string(EYEHAND_ASSETS_DIR) + "/rigs/mock.yaml";
  run_dump(rig, options);
  const auto& out = options.out_dir;
  EXPECT_TRUE(std::filesystem::exists(out / "left" / "000004.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "right" / "000000.png"));
  const cv::Mat img = cv::imread((out / "left" / "000000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(img.cols, 160);
  EXPECT_EQ(img.type(), CV_8UC3);

  std::ifstream csv(out / "frames.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("frame,tick,stamp_s,time_ns,sequence,status,arm_joint_1,", 0), 0u) << header;
  EXPECT_NE(header.find(",head_tilt_joint,"), std::string::npos) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 5);

  const std::string text = read_all(out / "manifest.json");
  const auto m = nlohmann::json::parse(text);
  EXPECT_EQ(m["format"], "eyehand-dump");
  EXPECT_EQ(m["frames"], 5);
  EXPECT_EQ(m["image"]["width"], 160);
  EXPECT_DOUBLE_EQ(m["intrinsics"]["fx"].get<double>(), 171.5);
  EXPECT_DOUBLE_EQ(m["baseline_m"].get<double>(), 0.12);
  EXPECT_EQ(m["seed"], 7);
  EXPECT_EQ(m["rig_file_fnv1a64"].get<std::string>().size(), 16u);
  EXPECT_EQ(m["eyehand_version"], "test");
  EXPECT_EQ(m["joints"].size(), 11u);
  EXPECT_EQ(m["complete"], true);
  EXPECT_GT(text.rfind("\"complete\""), text.rfind("\"frames\"")) << "complete is the last entry";
}

// The manifest's rig_file_fnv1a64 is FNV-1a 64 as published (docs/your-own-robot.md, "Image dumps"), so
// that anyone can check it with any FNV-1a implementation.
TEST(Dump, RigFileHashIsFnv1aAsPublished) {
  TempDir tmp("rig_hash");
  std::ofstream(tmp.path() / "rig.yaml", std::ios::binary) << "foobar";
  EXPECT_EQ(protocols::rig_file_hash(tmp.path() / "rig.yaml"), "85944171f73967e8");
}

TEST(Dump, HeadFollowsTheHandWhenGroundTruthIsThere) {
  Rig rig(config_from_text(mock_rig_yaml()));
  rig.activate();
  std::vector<std::pair<std::string, std::vector<double>>> home;
  for (const auto& n : rig.joint_group_names()) home.emplace_back(n, rig.joint_group(n).last_command());
  for (std::uint64_t t = 0; t < 50; ++t) {
    write_scripted_motion(rig, rig.tick(), home);
    ASSERT_TRUE(rig.step());
  }
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();
  Eigen::Isometry3d eye = Eigen::Isometry3d::Identity();
  ASSERT_TRUE(rig.ground_truth()->link_position("hand_led", hand));
  ASSERT_TRUE(rig.ground_truth()->link_pose("camera_optical_frame", eye));
  const Eigen::Vector3d c = eye.inverse() * hand;
  EXPECT_LT(std::atan2(std::hypot(c.x(), c.y()), c.z()), 0.05) << "the hand is within 3 deg of the line of sight";
}

TEST(Dump, RefusesANonEmptyOutputFolder) {
  TempDir tmp("dump_nonempty");
  std::ofstream(tmp.path() / "x") << "x";
  Rig rig(config_from_text(mock_rig_yaml()));
  DumpOptions options;
  options.out_dir = tmp.path();
  EXPECT_THROW(run_dump(rig, options), std::runtime_error);
}

}  // namespace
}  // namespace eyehand::rig::testing
