// `kill -9` at seeded random moments during `eyehand dump --record`: no output ever
// claims a completeness it lacks, and a rerun with --force starts cleanly and finishes.
#include "rig/recording.h"
#include "tests/tools/kill.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using namespace eyehand::testing;

// A dump folder claims completeness only with every frame it lists in place.
void expect_dump_honest(const fs::path& out) {
  const fs::path manifest = out / "manifest.json";
  if (!fs::exists(manifest)) return;  // not complete, and says nothing
  std::ifstream in(manifest);
  const auto m = nlohmann::json::parse(in);  // renamed into place whole: always parses
  if (!m.value("complete", false)) return;
  ASSERT_TRUE(fs::exists(out / "frames.csv"));
  for (int i = 0; i < m.at("frames").get<int>(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", i);
    EXPECT_TRUE(fs::exists(out / "left" / name)) << name;
    EXPECT_TRUE(fs::exists(out / "right" / name)) << name;
  }
}

// A recording is either refused as incomplete or reads whole.
void expect_recording_honest(const fs::path& rec) {
  if (!fs::exists(rec) || !eyehand::rig::recording_is_complete(rec)) {
    if (fs::exists(rec / "manifest.json")) {
      EXPECT_THROW(eyehand::rig::RecordingReader{rec}, std::runtime_error);
    }
    return;
  }
  eyehand::rig::RecordingReader reader(rec);
  EXPECT_FALSE(reader.frames().empty());
}

TEST(KillNine, DumpWithRecordingNeverClaimsWhatItLacksAndRerunsCleanly) {
  TempDir tmp;
  const std::string out = (tmp.path() / "dump").string(), rec = (tmp.path() / "rec").string();
  const std::vector<std::string> args{"dump", "--frames", "8", "--every", "2", "--force", "--out", out, "--record", rec};
  const auto whole = time_whole_run(args, tmp.path() / "whole.log").total;
  int killed = 0;
  for (const auto ms : kill_moments(20261216, 4, whole / 20, whole * 9 / 10)) {  // seeded: a failure reproduces
    SCOPED_TRACE("killed after " + std::to_string(ms.count()) + " ms of a " + std::to_string(whole.count()) + " ms run");
    killed += run_and_kill(args, KillAt::moment(ms));
    expect_dump_honest(out);
    expect_recording_honest(rec);
  }
  EXPECT_GT(killed, 0) << "no run was interrupted: the moments are too late for this machine";
  // A rerun over the remains finishes and is complete.
  time_whole_run(args, tmp.path() / "rerun.log");
  std::ifstream in(fs::path(out) / "manifest.json");
  EXPECT_TRUE(nlohmann::json::parse(in).value("complete", false));
  EXPECT_TRUE(eyehand::rig::recording_is_complete(rec));
  expect_dump_honest(out);
  expect_recording_honest(rec);
}

}  // namespace
