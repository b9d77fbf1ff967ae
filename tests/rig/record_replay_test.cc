// Recording a run and replaying it gives the same observations, bit for bit; an
// interrupted recording is refused by replay.
#include "tests/rig/backend_cases.h"

#include "rig/recording.h"

#include <nlohmann/json.hpp>

#include <csignal>
#include <fstream>
#include <sys/wait.h>

namespace eyehand::rig::testing {
namespace {

// Hashes of every observation of a scripted run.
std::vector<std::uint64_t> observation_hashes(Rig& rig, int ticks) {
  std::vector<std::uint64_t> out;
  Observation obs;
  (void)rig.observe(obs);
  out.push_back(hash_observation(obs));
  for (int t = 0; t < ticks; ++t) {
    write_script(rig, rig.tick());
    if (!rig.step()) break;
    (void)rig.observe(obs);
    out.push_back(hash_observation(obs));
  }
  return out;
}

void expect_replay_identical(const RigConfig& live_config, int ticks) {
  TempDir tmp("record");
  const auto dir = tmp.path() / "rec";
  std::vector<std::uint64_t> live;
  {
    Rig rig(live_config);
    rig.record_to(dir);
    rig.activate();
    live = observation_hashes(rig, ticks);
    rig.deactivate();
  }
  ASSERT_TRUE(recording_is_complete(dir));
  auto replay = open_rig(dir.string());
  replay->activate();
  const auto replayed = observation_hashes(*replay, ticks);
  ASSERT_EQ(replayed.size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i) EXPECT_EQ(replayed[i], live[i]) << "observation " << i;
  // Past the end: a status, not a crash.
  EXPECT_EQ(replay->step().code(), StatusCode::kEndOfStream);
  EXPECT_EQ(replay->step().code(), StatusCode::kEndOfStream);
}

TEST(RecordReplay, MockRunReplaysBitIdentical) { expect_replay_identical(config_from_text(mock_rig_yaml()), 30); }

TEST(RecordReplay, FaultyMockRunReplaysItsFaults) {
  expect_replay_identical(
      config_from_text(mock_rig_yaml("mock", "", "noise_stddev: 0.01, latency_ticks: 1", "drop_every: 4, duplicate_every: 5, noise_stddev: 2")), 20);
}

TEST(RecordReplay, SimulatedRunReplaysBitIdentical) { expect_replay_identical(config_from_text(sim_rig_yaml()), 15); }

TEST(RecordReplay, ReplayAcceptsCommandsButPlaysTheRecording) {
  auto replay = open_rig(mock_recording().string());
  replay->activate();
  JointGroupState before;
  ASSERT_TRUE(replay->arm().read(before));
  std::vector<double> q = replay->arm().last_command();
  q[0] += 0.5;
  EXPECT_TRUE(replay->arm().write(JointCommand::position(q)));
  EXPECT_EQ(replay->arm().goal(), q);
  q[1] = std::nan("");
  EXPECT_EQ(replay->arm().write(JointCommand::position(q)).code(), StatusCode::kInvalidArgument);
  RecordingReader reader(mock_recording());
  ASSERT_TRUE(replay->step());
  JointGroupState after;
  ASSERT_TRUE(replay->arm().read(after));
  EXPECT_EQ(after.position, reader.group("arm")[1].state.position);
  EXPECT_EQ(replay->clock(), nullptr) << "a replay has no simulated clock to step";
}

TEST(RecordReplay, RecordingFilesAreComplete) {
  const auto& dir = mock_recording();
  RecordingReader reader(dir);
  EXPECT_EQ(reader.frames().size(), 41u);
  EXPECT_EQ(reader.group("arm").size(), 41u);
  EXPECT_TRUE(std::filesystem::exists(dir / "left" / "000040.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "commands_arm.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "rig.yaml"));
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  }
  // "complete" is the manifest's last entry.
  std::ifstream in(dir / "manifest.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"complete\": true"), std::string::npos);
  EXPECT_GT(text.find("\"complete\""), text.find("\"frames\""));
}

TEST(RecordReplay, KilledRecordingIsRefusedByReplay) {
  TempDir tmp("killed");
  const auto dir = tmp.path() / "rec";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child records a few ticks and is killed before it can finish.
    Rig rig(config_from_text(mock_rig_yaml()));
    rig.record_to(dir);
    rig.activate();
    run_and_hash(rig, 5);
    std::raise(SIGKILL);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_TRUE(std::filesystem::exists(dir / "manifest.json")) << "the recording had started";
  EXPECT_FALSE(recording_is_complete(dir));
  EXPECT_FALSE(std::filesystem::exists(dir / "frames.csv")) << "a CSV appears only when complete";
  try {
    RecordingReader reader(dir);
    FAIL() << "an interrupted recording was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("incomplete"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(open_rig(dir.string()), std::runtime_error);
}

TEST(RecordReplay, ALoopThatNeverObservesTickZeroStillReplays) {
  // The state at activation is recorded once, so the replay can activate from it.
  TempDir tmp("no_tick0");
  const auto dir = tmp.path() / "rec";
  std::vector<std::uint64_t> live;
  {
    Rig rig(config_from_text(mock_rig_yaml()));
    rig.record_to(dir);
    rig.activate();
    Observation obs;
    for (int t = 0; t < 5; ++t) {
      write_script(rig, rig.tick());
      ASSERT_TRUE(rig.step());
      ASSERT_TRUE(rig.observe(obs));
      live.push_back(hash_observation(obs));
    }
    rig.cleanup();
  }
  RecordingReader reader(dir);
  ASSERT_EQ(reader.frames().size(), 6u);
  EXPECT_EQ(reader.frames()[0].tick, 0u);
  EXPECT_EQ(reader.frames()[1].tick, 1u);
  auto replay = open_rig(dir.string());
  replay->activate();
  Observation obs;
  for (int t = 0; t < 5; ++t) {
    ASSERT_TRUE(replay->step());
    ASSERT_TRUE(replay->observe(obs));
    EXPECT_EQ(hash_observation(obs), live[t]) << "tick " << t + 1;
  }
}

TEST(RecordReplay, RecordingRefusesANonEmptyFolder) {
  TempDir tmp("nonempty");
  std::ofstream(tmp.path() / "something") << "x";
  Rig rig(config_from_text(mock_rig_yaml()));
  rig.record_to(tmp.path());
  EXPECT_THROW(rig.activate(), std::runtime_error);
  EXPECT_EQ(rig.lifecycle_state(), LifecycleState::kInactive);
  EXPECT_FALSE(rig.arm().is_active());
}

TEST(RecordReplay, RecordingViaTheRigDescription) {
  TempDir tmp("yaml_record");
  const auto dir = tmp.path() / "rec";
  Rig rig(config_from_text(mock_rig_yaml("mock", "record: \"" + dir.string() + "\"\n")));
  rig.activate();
  run_and_hash(rig, 3);
  rig.cleanup();
  EXPECT_TRUE(recording_is_complete(dir));
}

TEST(RecordReplay, ARigNamedWithQuotesRecordsAndReplays) {
  TempDir tmp("quoted");
  const auto dir = tmp.path() / "rec \"A\": 1";  // a folder name that is no plain YAML scalar either
  std::string yaml = mock_rig_yaml();
  const std::string plain = "name: test-mock\n";
  ASSERT_EQ(yaml.find(plain), 0u);
  yaml.replace(0, plain.size(), "name: 'lab \"A\"'\n");
  std::vector<std::uint64_t> live;
  {
    Rig rig(config_from_text(yaml));
    EXPECT_EQ(rig.config().name, "lab \"A\"");
    rig.record_to(dir);
    rig.activate();
    live = observation_hashes(rig, 6);
    rig.cleanup();
  }
  ASSERT_TRUE(recording_is_complete(dir));
  const RigConfig replay_cfg = replay_rig_config(dir);
  EXPECT_EQ(replay_cfg.name, "replay of lab \"A\"");
  Rig replay(replay_cfg);
  replay.activate();
  EXPECT_EQ(observation_hashes(replay, 6), live);
}

TEST(RecordReplay, BackendInfoIsOneJsonDocument) {
  Rig rig(config_from_text(mock_rig_yaml()));
  rig.configure();
  const auto info = nlohmann::json::parse(rig.backend_info_json());
  ASSERT_TRUE(info.is_object());
  EXPECT_EQ(info.at("mock").at("backend"), "mock");
}

TEST(RecordReplay, DefaultSimRigKeepsAQuotedUrdfPath) {
  TempDir tmp("quoted_urdf");
  const std::filesystem::path assets = tmp.path() / "a \"b\": c";
  std::filesystem::copy(EYEHAND_ASSETS_DIR, assets, std::filesystem::copy_options::recursive);
  const std::filesystem::path urdf = assets / "urdf" / "eyehand_rig.urdf";
  const RigConfig cfg = default_sim_rig_config(urdf);
  EXPECT_EQ(model_urdf(cfg), urdf);
  EXPECT_EQ(cfg.components.size(), 4u);
}

}  // namespace
}  // namespace eyehand::rig::testing
