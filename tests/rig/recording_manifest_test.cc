// A recording's manifest is checked field by field: a mistyped, out-of-range or unsafe
// value is an error naming the file, never an escaped JSON exception, a silent default or
// a conversion that cannot hold the value. Cases found by fuzz_recording (tests/fuzz).
#include "rig/recording.h"

#include "tests/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace eyehand::rig {
namespace {

using eyehand::testing::TempDir;

// A small, valid manifest: one joint group of two joints, a camera.
nlohmann::json valid_manifest() {
  return nlohmann::json::parse(R"({
    "format": "eyehand-recording", "format_version": 1, "rig_name": "lab", "seed": 3,
    "tick_seconds": 0.04, "model": "",
    "joint_groups": [{"name": "head", "joints": [
      {"name": "pan", "kind": "revolute", "lower": -1.5, "upper": 1.5, "max_velocity": 1.0, "max_effort": 0.0},
      {"name": "tilt", "kind": "revolute", "lower": -0.8, "upper": 0.5, "max_velocity": 1.0, "max_effort": 0.0}]}],
    "stereo": {"name": "stereo", "width": 64, "height": 48, "fx": 60.0, "fy": 60.0, "cx": 31.5, "cy": 23.5, "baseline": 0.12},
    "backend_info": {}, "observations": 0, "frames": 0, "complete": true})");
}

// The error parsing `m` gives, "accepted" when it parses.
std::string error_of(const nlohmann::json& m) {
  try {
    parse_recording_manifest(m.dump(), "rec/manifest.json");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rec/manifest.json"), std::string::npos) << "names the file: " << what;
    return what;
  }
  return "accepted";
}

TEST(RecordingManifest, TheValidManifestReads) {
  const RecordingLayout layout = parse_recording_manifest(valid_manifest().dump(), "rec/manifest.json");
  EXPECT_EQ(layout.rig_name, "lab");
  EXPECT_EQ(layout.seed, 3u);
  ASSERT_EQ(layout.groups.size(), 1u);
  EXPECT_EQ(layout.groups[0].second.joints[1].upper, 0.5);
  ASSERT_TRUE(layout.stereo.has_value());
  EXPECT_EQ(layout.stereo->width, 64);
}

TEST(RecordingManifest, MistypedFieldsAreErrorsNamingTheFile) {
  auto m = valid_manifest();
  m["format_version"] = "1";  // a string: nlohmann's value() used to throw its own type_error
  EXPECT_NE(error_of(m).find("format_version \"1\""), std::string::npos);
  m = valid_manifest();
  m["format_version"] = 1e300;  // a float past int's range: used to reach a conversion
  EXPECT_NE(error_of(m).find("format_version"), std::string::npos);
  m = valid_manifest();
  m["complete"] = 1;
  EXPECT_NE(error_of(m).find("incomplete"), std::string::npos);
  m = valid_manifest();
  m["seed"] = -1;  // used to wrap to 2^64 - 1
  EXPECT_NE(error_of(m).find("seed = -1"), std::string::npos);
  m = valid_manifest();
  m["joint_groups"] = 5;
  EXPECT_NE(error_of(m).find("joint_groups"), std::string::npos);
}

TEST(RecordingManifest, CameraSizesAreCheckedBeforeAnyConversion) {
  for (const nlohmann::json& width : {nlohmann::json(1e300), nlohmann::json(-4), nlohmann::json(64.5), nlohmann::json(1 << 20)}) {
    auto m = valid_manifest();
    m["stereo"]["width"] = width;
    EXPECT_NE(error_of(m).find("stereo.width"), std::string::npos) << width;
  }
  auto m = valid_manifest();
  m["stereo"]["fx"] = -1.0;
  EXPECT_NE(error_of(m).find("fx"), std::string::npos);
}

TEST(RecordingManifest, GroupAndJointProblemsAreNamed) {
  auto m = valid_manifest();
  m["joint_groups"][0]["name"] = "../../elsewhere";  // would name joints_../../elsewhere.csv
  EXPECT_NE(error_of(m).find("cannot name a file"), std::string::npos);
  m = valid_manifest();
  m["joint_groups"].push_back(m["joint_groups"][0]);
  EXPECT_NE(error_of(m).find("'head' appears twice"), std::string::npos);
  m = valid_manifest();
  m["joint_groups"][0]["joints"][0]["kind"] = "spherical";  // used to read as revolute
  EXPECT_NE(error_of(m).find("unknown kind 'spherical'"), std::string::npos);
  m = valid_manifest();
  m["joint_groups"][0]["joints"][1]["lower"] = 2.0;
  EXPECT_NE(error_of(m).find("joint 'tilt': lower 2 > upper 0.5"), std::string::npos);
  m = valid_manifest();
  m["joint_groups"][0]["joints"][1]["name"] = "pan";
  EXPECT_NE(error_of(m).find("'pan': appears twice"), std::string::npos);
}

TEST(RecordingManifest, OpenLimitsOfAContinuousJointRoundTrip) {
  TempDir tmp("continuous");
  RecordingLayout layout;
  layout.rig_name = "wheel";
  layout.groups.push_back({"wheel", JointGroupSpec{{{"spin", JointKind::kRevolute, -INFINITY, INFINITY, 2.0, 0.0}}}});
  {
    Recorder recorder(tmp.path() / "rec", layout, "components: {}\n");
    recorder.finish();
  }
  // JSON has no infinity: the open limits are written as null and read back as infinite.
  const RecordingReader reader(tmp.path() / "rec");
  const JointSpec& spin = reader.layout().groups.at(0).second.joints.at(0);
  EXPECT_EQ(spin.lower, -INFINITY);
  EXPECT_EQ(spin.upper, INFINITY);
}

TEST(RecordingManifest, CompletenessOfANonBooleanIsFalseNotAThrow) {
  TempDir tmp("complete");
  auto m = valid_manifest();
  m["complete"] = "yes";
  std::ofstream(tmp.path() / "manifest.json") << m.dump();
  EXPECT_FALSE(recording_is_complete(tmp.path()));
  EXPECT_THROW(RecordingReader{tmp.path()}, std::runtime_error);
}

}  // namespace
}  // namespace eyehand::rig
