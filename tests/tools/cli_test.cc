// Bad command lines get messages that name the value and the accepted range; the
// rig argument is recognised by content; a mistyped command is named.
#include "tests/tools/program.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>
#include <sys/wait.h>

namespace {

using namespace eyehand::testing;
namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A plugin's configuration errors (a misspelt key, a wrong type, a check of its own
// through Params::fail) are messages and an exit code of 1, never a crash: the plugin's
// exception is not left without its code (the plugin beside the program, loaded_mock).
TEST(Cli, APluginsConfigErrorIsItsMessageAndExitCodeOne) {
  TempDir tmp;
  const std::pair<std::string, std::string> cases[] = {
      {"time_constnt: 0.08", "rig.yaml:7: components.arm.time_constnt: unknown key"},
      {"time_constant: fast", "rig.yaml:7: components.arm.time_constant: expected a number, got 'fast'"},
      {"initial: [1, 2]", "rig.yaml:7: components.arm.initial: expected 7 numbers (one per joint), got 2"},
  };
  for (const auto& [key, expected] : cases) {
    const fs::path rig = tmp.path() / "rig.yaml";
    std::ofstream(rig) << "name: t\ncomponents:\n  head: {backend: loaded_mock}\n  stereo: {backend: loaded_mock}\n"
                          "  arm:\n    backend: loaded_mock\n    " << key << "\n";
    const Result r = run("probe --rig " + quoted(rig.string()));
    EXPECT_EQ(r.exit_code, 1) << key << ": " << r.output;
    EXPECT_TRUE(has(r.output, expected)) << r.output;
  }
}

TEST(Cli, HugeSecondsAreRefusedWithTheRange) {
  TempDir tmp;
  const Result r = run("sim --seconds 1e12 --out " + quoted((tmp.path() / "o").string()));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "expected seconds in (0, 1e+06] s, got '1e12'")) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "o")) << "nothing written";
}

TEST(Cli, BadFrameCountsNameTheValueAndTheRange) {
  TempDir tmp;
  for (const char* bad : {"-1", "0", "abc", "3x", "1e3"}) {
    const Result r = run(std::string("dump --frames ") + bad + " --out " + quoted((tmp.path() / "o").string()));
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_TRUE(has(r.output, std::string("expected an integer in [1, 100000000], got '") + bad + "'")) << r.output;
    EXPECT_LT(r.output.size(), 400u) << "a short message, no 309-digit range: " << r.output;
  }
}

TEST(Cli, AMistypedCommandIsNamedWithTheNearestOne) {
  const Result r = run("infos");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.output, "unknown command 'infos' (did you mean 'info'?)")) << r.output;
  EXPECT_TRUE(has(r.output, "dump")) << "lists the commands: " << r.output;
  const Result far = run("zzzzzzzz");
  EXPECT_TRUE(has(far.output, "unknown command 'zzzzzzzz'")) << far.output;
  EXPECT_FALSE(has(far.output, "did you mean")) << far.output;
}

TEST(Cli, AUrdfSavedAsXmlIsReadAsAUrdf) {
  TempDir tmp;
  const fs::path assets = EYEHAND_ASSETS_DIR;
  fs::copy(assets, tmp.path() / "assets", fs::copy_options::recursive);
  const fs::path xml = tmp.path() / "assets" / "urdf" / "robot.xml";
  fs::rename(tmp.path() / "assets" / "urdf" / "eyehand_rig.urdf", xml);
  const Result r = run("info --json --rig " + quoted(xml.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "\"arm_joint_2\"")) << r.output;
}

TEST(Cli, InfoDescribesTheRobotOfARecording) {
  TempDir tmp;
  const std::string rec = (tmp.path() / "rec").string();
  const Result dump = run("dump --frames 1 --out " + quoted((tmp.path() / "d").string()) + " --record " + quoted(rec));
  ASSERT_EQ(dump.exit_code, 0) << dump.output;
  const Result r = run("info --json --rig " + quoted(rec));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "\"head_pan_joint\"")) << r.output;
}

// The worked example of docs/your-own-robot.md: a public arm with a camera declared only in the rig file.
TEST(Cli, ViewAndDumpWorkOnAForeignArmWithACameraFromTheRigFile) {
  TempDir tmp;
  const std::string rig = quoted(std::string(EYEHAND_ASSETS_DIR) + "/rigs/kr5_example.yaml");
  const Result view = run("view --rig " + rig + " --frames 2 --every 5 --out " + quoted((tmp.path() / "v").string()));
  ASSERT_EQ(view.exit_code, 0) << view.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "v" / "view_000001.png"));
  const Result dump = run("dump --rig " + rig + " --frames 3 --out " + quoted((tmp.path() / "d").string()));
  ASSERT_EQ(dump.exit_code, 0) << dump.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "d" / "left" / "000002.png"));
  EXPECT_TRUE(fs::exists(tmp.path() / "d" / "cameras" / "wrist" / "000002.png"));  // the mono camera in the hand
  std::ifstream manifest(tmp.path() / "d" / "manifest.json");
  const std::string text((std::istreambuf_iterator<char>(manifest)), std::istreambuf_iterator<char>());
  // The rig file's camera, not a default one.
  EXPECT_TRUE(has(text, "\"fx\": 600.0")) << text;
  EXPECT_TRUE(has(text, "\"baseline_m\": 0.12")) << text;
  EXPECT_TRUE(has(text, "\"shoulder_yaw\"")) << text;
  const Result info = run("info --rig " + rig);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_TRUE(has(info.output, "stereo (backend sim): 640x480 px, fx 600.0 fy 600.0")) << info.output;
  EXPECT_TRUE(has(info.output, "wrist (mono camera, backend sim): 320x240 px, fx 343.1 fy 343.1, cx 159.5 cy 119.5, on link palm"))
      << info.output;
}

// A rig that composes URDFs: info names each attached file and lists the parts' joints.
TEST(Cli, InfoNamesTheAttachedUrdfs) {
  const std::string assets = EYEHAND_ASSETS_DIR;
  const Result info = run("info --rig " + quoted(assets + "/rigs/kr5_pan_tilt.yaml"));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_TRUE(has(info.output, "with head (" + (fs::path(assets) / "urdf/pan_tilt_head.urdf").lexically_normal().string() + ") on world"))
      << info.output;
  EXPECT_TRUE(has(info.output, "with hand (" + (fs::path(assets) / "urdf/hand_marker.urdf").lexically_normal().string() + ") on palm"))
      << info.output;
  EXPECT_TRUE(has(info.output, "head_pan_joint")) << info.output;
  EXPECT_TRUE(has(info.output, "hand_attach_joint")) << info.output;
}

// info --renderer: the EGL device list and the GL strings of the default rig's renderer
// (Mesa's llvmpipe here); a rig naming a device EGL lacks fails, listing the devices.
TEST(Cli, InfoRendererListsTheDevicesAndTheRendererARigGets) {
  const Result info = run("info --renderer");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_TRUE(has(info.output, "EGL devices:\n  0: software (EGL_MESA_device_software")) << info.output;
  EXPECT_TRUE(has(info.output, "render device auto: ")) << info.output;
  EXPECT_TRUE(has(info.output, "GL renderer: llvmpipe")) << info.output;
  EXPECT_TRUE(has(info.output, "GL vendor:   ")) << info.output;
  TempDir tmp;
  const fs::path rig = tmp.path() / "rig.yaml";
  std::ofstream(rig) << "backends:\n  sim:\n    urdf: \"" << EYEHAND_ASSETS_DIR
                     << "/urdf/eyehand_rig.urdf\"\n    render: {device: 7}\ncomponents:\n  arm: {backend: sim}\n"
                        "  stereo: {backend: sim, width: 64, height: 48}\n";
  const Result bad = run("info --renderer --rig " + quoted(rig.string()));
  EXPECT_NE(bad.exit_code, 0) << bad.output;
  EXPECT_TRUE(has(bad.output, "render device 7: no such EGL device")) << bad.output;
  EXPECT_TRUE(has(bad.output, "  0: software")) << bad.output;
}

TEST(Cli, TheHandEyeCommandsSayWhatAForeignRigLacks) {
  TempDir tmp;
  const std::string rig = quoted(std::string(EYEHAND_ASSETS_DIR) + "/rigs/kr5_example.yaml");
  for (const std::string command : {"train --quick", "track --ticks 5"}) {
    const Result r = run(command + " --rig " + rig + " --out " + quoted((tmp.path() / "o").string()) + " --force");
    EXPECT_NE(r.exit_code, 0) << command;
    EXPECT_TRUE(has(r.output, "cannot run the hand-eye experiments")) << r.output;
    EXPECT_TRUE(has(r.output, "a joint group 'head' with a pan and a tilt joint")) << r.output;
    EXPECT_TRUE(has(r.output, "hand_led")) << r.output;
    EXPECT_TRUE(has(r.output, "The rig has joint groups arm (6 joints) and a stereo camera (mono cameras: wrist)")) << r.output;
  }
}

// The default rig with its head turned away from the arm (its post yawed by 180 deg): the
// hand is never in view. The commands must say so and fail, not report a result.
std::string rig_looking_away(const fs::path& dir) {
  std::ifstream in(std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml");
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string post = "rpy: [0, 0, -1.7736]";
  const auto at = yaml.find(post);
  EXPECT_NE(at, std::string::npos);
  yaml.replace(at, post.size(), "rpy: [0, 0, 1.3680]");
  const auto model = yaml.find("model: ../");
  yaml.replace(model, 10, "model: " + std::string(EYEHAND_ASSETS_DIR) + "/");
  const fs::path rig = dir / "away.yaml";
  std::ofstream(rig) << yaml;
  return rig.string();
}

TEST(Cli, TrackAndTrainSayWhenTheHandIsNeverFixated) {
  TempDir tmp;
  const std::string rig = quoted(rig_looking_away(tmp.path()));
  const Result track = run("track --ticks 10 --rig " + rig + " --out " + quoted((tmp.path() / "t").string()));
  EXPECT_EQ(track.exit_code, 1) << track.output;
  EXPECT_TRUE(has(track.output, "the hand was never fixated: lost in 10 of 10 ticks (0.4 s)")) << track.output;
  // train says how often the head had the hand before anything trains on nothing.
  const Result train = run("train --quick --stage1-samples 10 --rig " + rig + " --out " + quoted((tmp.path() / "n").string()));
  EXPECT_NE(train.exit_code, 0) << train.output;
  EXPECT_TRUE(has(train.output, "stage 1: training data: the hand was fixated in 0 of ")) << train.output;
  EXPECT_FALSE(has(train.output, "blocks")) << "no word of the sweep's folds: " << train.output;
}

// The iCub-like humanoid's roles (assets/rigs/icub_like.yaml, experiments:): its eyes
// find the left hand's marker from the gaze start and keep it near both image centres
// (320 x 240) through stage 1's motion.
TEST(Cli, TrackFollowsTheIcubLikeHand) {
  TempDir tmp;
  const std::string rig = quoted(std::string(EYEHAND_ASSETS_DIR) + "/rigs/icub_like.yaml");
  const Result track = run("track --ticks 40 --rig " + rig + " --out " + quoted((tmp.path() / "t").string()));
  ASSERT_EQ(track.exit_code, 0) << track.output;
  EXPECT_TRUE(has(track.output, "warm-up: ")) << track.output;
  EXPECT_TRUE(has(track.output, "ticks, hand fixated")) << track.output;
  EXPECT_TRUE(has(track.output, "tracking: 40 ticks, hand lost in 0 ")) << track.output;
  const auto at = track.output.find("cyclopean error: RMS ");
  ASSERT_NE(at, std::string::npos) << track.output;
  const double rms_px = std::stod(track.output.substr(at + 21));
  EXPECT_LT(rms_px, 8.0) << track.output;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// `eyehand sim` runs the rig's own physics settings: without gravity the arm needs no
// holding torque (the efforts of the first tick are small against those under the
// default gravity), and a key the physics section does not have is named.
TEST(Cli, SimRunsTheRigFilesPhysicsSettings) {
  TempDir tmp;
  auto write_rig = [&](const std::string& name, const std::string& physics) {
    std::ofstream(tmp.path() / name) << "name: " << name << "\nbackends:\n  sim:\n    urdf: "
                                     << std::string(EYEHAND_ASSETS_DIR) << "/urdf/eyehand_rig.urdf\n"
                                     << "    physics: {" << physics << "}\ncomponents:\n  arm: {backend: sim}\n";
    return quoted((tmp.path() / name).string());
  };
  // The largest |effort| in the first row of joint_states.csv.
  auto first_efforts = [&](const std::string& rig, const std::string& out) {
    const Result r = run("sim --seconds 0.2 --rig " + rig + " --out " + quoted((tmp.path() / out).string()));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream csv(tmp.path() / out / "joint_states.csv");
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    const auto names = split_csv_line(header), values = split_csv_line(row);
    EXPECT_EQ(names.size(), values.size());
    double most = 0;
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
      if (has(names[i], ".effort")) most = std::max(most, std::abs(std::stod(values[i])));
    }
    return most;
  };
  const double with_gravity = first_efforts(write_rig("g.yaml", ""), "g");
  const double without = first_efforts(write_rig("zero_g.yaml", "gravity: 0"), "zero_g");
  EXPECT_GT(with_gravity, 10.0);
  EXPECT_LT(without, 0.2 * with_gravity) << "the rig's gravity: 0 was not used";
  const Result bad = run("sim --seconds 0.1 --rig " + write_rig("bad.yaml", "gravty: 0") + " --out " +
                         quoted((tmp.path() / "bad").string()));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_TRUE(has(bad.output, "gravty")) << bad.output;
}

TEST(Cli, CalibrateNamesABadBoardAndAMissingPairFolder) {
  TempDir tmp;
  const Result bad_board = run("calibrate --pairs " + quoted(tmp.path().string()) + " --board 9by6 --out " +
                               quoted((tmp.path() / "o").string()));
  EXPECT_NE(bad_board.exit_code, 0);
  EXPECT_TRUE(has(bad_board.output, "--board '9by6'")) << bad_board.output;
  // Past int's range: sscanf("%d") made this undefined behaviour (in practice a wrapped 6x6).
  const Result huge_board = run("calibrate --pairs " + quoted(tmp.path().string()) + " --board 4294967302x6 --out " +
                                quoted((tmp.path() / "o").string()));
  EXPECT_NE(huge_board.exit_code, 0);
  EXPECT_TRUE(has(huge_board.output, "--board '4294967302x6'")) << huge_board.output;
  const Result no_pairs = run("calibrate --pairs " + quoted((tmp.path() / "none").string()) + " --out " +
                              quoted((tmp.path() / "o").string()));
  EXPECT_NE(no_pairs.exit_code, 0);
  EXPECT_TRUE(has(no_pairs.output, "left/ and right/")) << no_pairs.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "o")) << "nothing written";
}

TEST(Cli, GeometryNamesABadHoldAndReportsACheckedChoice) {
  TempDir tmp;
  const fs::path out = tmp.path() / "o";
  for (const char* bad : {"arm_joint_5", "arm_joint_5=", "arm_joint_5=0,x", "=0"}) {
    const Result r = run(std::string("geometry --quick --hold ") + bad + " --out " + quoted(out.string()));
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_TRUE(has(r.output, std::string("--hold '") + bad + "'")) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "nothing written";
  }
  const Result unknown = run("geometry --quick --hold no_such_joint=0 --out " + quoted(out.string()));
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_TRUE(has(unknown.output, "no_such_joint")) << unknown.output;
  // Two head placements, both postures of arm_joint_5: the rig's own row, the ranking, and
  // the best drawn by the renderer with the LED looked for in both eyes.
  const Result r = run("geometry --quick --force --head-x 1.0,1.4 --head-y 1.4 --head-z 1.6 --check 1 --check-frames 8 "
                       "--out " + quoted(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "this rig   head (1.00, 1.80, 1.60) m")) << r.output;
  EXPECT_TRUE(has(r.output, "renderer check #0")) << r.output;
  EXPECT_TRUE(has(r.output, "scored on 3 validation seeds")) << r.output;
  EXPECT_TRUE(has(r.output, "rule pick ")) << r.output;
  std::ifstream md(out / "summary.md");
  const std::string summary((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(has(summary, "## Checked in the renderer")) << summary;
  EXPECT_TRUE(fs::exists(out / "geometry.png"));
  std::ifstream csv(out / "candidates.csv");
  const long lines = std::count(std::istreambuf_iterator<char>(csv), std::istreambuf_iterator<char>(), '\n');
  EXPECT_EQ(lines, 1 + 1 + 2 * 2) << "header, this rig, 2 placements x 2 holds";
}

TEST(Cli, PointingNamesABadDetectionNoiseAndNoiseOnCollectedData) {
  TempDir tmp;
  const Result negative = run("pointing collect --samples 2 --detection-noise -1 --out " + quoted((tmp.path() / "a").string()));
  EXPECT_NE(negative.exit_code, 0);
  EXPECT_TRUE(has(negative.output, "--detection-noise")) << negative.output;
  const Result alone = run("pointing collect --samples 2 --teacher-own-detection --out " + quoted((tmp.path() / "b").string()));
  EXPECT_NE(alone.exit_code, 0);
  EXPECT_TRUE(has(alone.output, "teacher_own_detection needs detection_noise_px > 0")) << alone.output;
  const Result on_data = run("pointing reproduce --data " + quoted(tmp.path().string()) + " --detection-noise 1 --out " +
                             quoted((tmp.path() / "c").string()));
  EXPECT_NE(on_data.exit_code, 0);
  EXPECT_TRUE(has(on_data.output, "--detection-noise excludes --data")) << on_data.output;
}

TEST(Cli, EveryCommandRefusesANonEmptyOutputFolderUnlessForced) {
  TempDir tmp;
  const fs::path out = tmp.path() / "o";
  fs::create_directories(out);
  {
    std::FILE* f = std::fopen((out / "stale.csv").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("from an earlier run", f);
    std::fclose(f);
  }
  for (const std::string command : {"sim --seconds 0.1", "view --frames 1", "track", "dump --frames 1",
                                     "train --quick", "pointing collect --samples 1", "twin", "geometry --quick"}) {
    const Result r = run(command + " --out " + quoted(out.string()));
    EXPECT_NE(r.exit_code, 0) << command;
    EXPECT_TRUE(has(r.output, "--out '" + out.string() + "': the folder is not empty")) << command << ": " << r.output;
  }
  EXPECT_TRUE(fs::exists(out / "stale.csv"));
  const Result forced = run("sim --seconds 0.1 --force --out " + quoted(out.string()));
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_FALSE(fs::exists(out / "stale.csv")) << "--force empties the folder first";
  EXPECT_TRUE(fs::exists(out / "joint_states.csv"));
}

// What the rig file makes of the robot: its groups (given, or the backend's defaults),
// the home it sets and where the base is, also when the simulator chose the height.
TEST(Cli, InfoShowsTheGroupsHomeBaseAndSceneOfARigFile) {
  TempDir tmp;
  const fs::path rig = tmp.path() / "humanoid.yaml";
  std::ofstream(rig) << "name: standing\nmodel: \"" << EYEHAND_TEST_FIXTURES << "/rig/humanoid.urdf\"\n"
                     << "base: {xyz: [1, 2, 0], rpy: [0, 0, 0.5], mode: auto}\nhome: {neck_yaw: 0.25}\n"
                     << "scene: {objects: {table: {box: [0.5, 0.5, 0.5], xyz: [2, 0, 0.25]}}}\n"
                     << "components:\n  legs: {backend: sim, kind: joint_group, joints: [left_hip, left_knee]}\n";
  const Result r = run("info --rig " + quoted(rig.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "legs (backend sim): left_hip, left_knee")) << r.output;
  EXPECT_TRUE(has(r.output, "neck_yaw = 0.2500")) << r.output;
  // The fixture's soles are 0.925 m below its pelvis at q = 0 (the head turned about the
  // vertical changes no height).
  EXPECT_TRUE(has(r.output, "base: auto, xyz [1.0000, 2.0000, 0.9250] m, rpy [0.0000, 0.0000, 0.5000] rad (the height the simulator chose)"))
      << r.output;
  EXPECT_TRUE(has(r.output, "table: box at [2.000, 0.000, 0.250] m, static")) << r.output;
  const Result j = run("info --json --rig " + quoted(rig.string()));
  ASSERT_EQ(j.exit_code, 0) << j.output;
  EXPECT_TRUE(has(j.output, "\"mode\": \"auto\"")) << j.output;
  EXPECT_TRUE(has(j.output, "\"neck_yaw\": 0.25")) << j.output;
}

// A robot without <visual> would render as nothing: the simulator says so when a camera
// first needs drawing (view, dump, Python alike).
TEST(Cli, ViewWarnsAboutARobotWithoutVisuals) {
  TempDir tmp;
  const fs::path urdf = tmp.path() / "invisible.urdf";
  std::ofstream(urdf) << "<robot name='invisible'><link name='base'><collision><geometry><box size='0.2 0.2 0.2'/></geometry>"
                         "</collision></link><link name='arm'><inertial><mass value='1'/><inertia ixx='0.01' iyy='0.01' "
                         "izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial></link><joint name='j' type='revolute'><parent "
                         "link='base'/><child link='arm'/><origin xyz='0 0 0.3'/><axis xyz='0 0 1'/><limit lower='-1' "
                         "upper='1' effort='10' velocity='1'/></joint></robot>";
  const Result r = run("view --frames 1 --rig " + quoted(urdf.string()) + " --out " + quoted((tmp.path() / "v").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "invisible.urdf: the robot 'invisible' has no <visual> geometry: it is not drawn")) << r.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "v" / "view.mp4"));  // and the video beside the frames
  EXPECT_FALSE(fs::exists(tmp.path() / "v" / "view.partial.mp4"));
}

}  // namespace
