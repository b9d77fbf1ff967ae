// The rig file reference (docs/rig-file-reference.md) against the parser,
// both ways: every key the parser knows in a section is in the table, and every key the
// table lists there is one the parser knows. What the parser knows is what it says
// itself when it meets a key it does not: "unknown key (known here: ...)".
#include "tests/rig/rig_test_support.h"

#include "tests/assets.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace eyehand::rig::testing {
namespace {

std::vector<std::string> split_dots(const std::string& path) {
  std::vector<std::string> out;
  std::stringstream s(path);
  for (std::string part; std::getline(s, part, '.');) out.push_back(part);
  return out;
}

// The table's keys, each as its dotted segments: every row of the page whose first cell is
// one key in backticks. The page sits in docs/, beside the assets folder.
std::vector<std::vector<std::string>> documented_keys() {
  std::ifstream in(std::string(EYEHAND_ASSETS_DIR) + "/../docs/rig-file-reference.md");
  std::string line;
  std::vector<std::vector<std::string>> keys;
  const std::regex row(R"(^\| `([^`]+)` \|)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, row)) keys.push_back(split_dots(m[1]));
  }
  return keys;
}

// Whether a table segment stands for a section segment: equal, or a placeholder of the
// right kind (<group> for joint groups, <stereo> for the stereo camera, <mono> for a mono
// camera, <camera> for either, <name> for any component or a backend, <part> for an
// attached URDF).
bool segment_matches(const std::string& pattern, const std::string& actual) {
  if (pattern == actual) return true;
  if (pattern == "<name>") return true;
  if (pattern == "<joint>") return actual == "head_post_joint";
  if (pattern == "<part>") return actual == "marker";
  if (pattern == "<group>") return actual == "arm";
  if (pattern == "<stereo>") return actual == "stereo";
  if (pattern == "<mono>") return actual == "wrist";
  if (pattern == "<camera>") return actual == "stereo" || actual == "wrist";
  if (pattern == "<object>") return actual == "crate";
  return false;
}

// Keys the table documents directly in `section` (dotted; "" for the top level).
std::set<std::string> documented_in(const std::string& section) {
  const std::vector<std::string> s = section.empty() ? std::vector<std::string>{} : split_dots(section);
  std::set<std::string> out;
  for (const auto& key : documented_keys()) {
    if (key.size() <= s.size()) continue;
    bool match = true;
    for (std::size_t i = 0; i < s.size() && match; ++i) match = segment_matches(key[i], s[i]);
    if (match) out.insert(key[s.size()]);  // the key itself, or the section it lies in
  }
  return out;
}

// A simulated rig with every documented key set: the cameras on the URDF's frames
// (variant 0) or mounted, oriented by look_at (1) or by rpy (2).
YAML::Node full_rig(int variant) {
  YAML::Node doc = YAML::Load(R"(
name: reference
seed: 3
tick: 0.04
stale_tolerance: 0.02
plugin_path: []
package_path: []
base: {xyz: [0, 0, 0], rpy: [0, 0, 0], mode: fixed}
scene:
  floor: {collide: true, friction: 1.0, restitution: 0.0}
  objects:
    crate: {box: [0.1, 0.1, 0.1], xyz: [2, 0, 0.05], rpy: [0, 0, 0], mass: 0, rgba: [1, 0, 0, 1], friction: 0.5,
            restitution: 0, collide: true}
fixed_joints: {head_post_joint: {xyz: [1, 1, 0], rpy: [0, 0, -2.26892803]}}
home: {arm_joint_5: 1.5707963}
pointing_cube: {lo: [1.15, -0.35, 1.0], hi: [1.85, 0.35, 1.7]}
experiments:
  arm: {group: arm, joints: [arm_joint_2, arm_joint_4], home: {arm_joint_3: 1.5}, stage1: {lower: [-0.7, 0.8], upper: [0.5, 1.6], start: [0, 1]},
        stage2: {lower: [-0.7, 0.8], upper: [0.5, 1.6]}}
  gaze: {group: head, pan: head_pan_joint, tilt: head_tilt_joint, vergence: arm_joint_7, vergence_hold: 0, start: [0, -0.3],
         optical_frame: camera_optical_frame, mount: head_post_joint}
  hand_marker: {link: hand_led, xyz: [0, 0, 0], radius: 0.012, color: red}
  target_marker: {radius: 0.006, color: blue}
  pointing: {joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4, arm_joint_5, arm_joint_6, arm_joint_7],
             home: [0, 0, 0, 0, 0, 0, 0], start_target: [1.4, -0.75, 1.35], shoulder: arm_joint_2, reach: 0.98,
             projection_radius: 0.95}
backends:
  sim:
    step_deadline: 30
    physics: {substeps: 10, time_step: 0.004, gravity: -9.81, control_frequency_hz: 10, control_damping_ratio: 1,
              gravity_compensation: true, limit_velocity: true, solver_iterations: 10,
              self_collision: adjacent_excluded}
    render: {noise_stddev: 0, msaa_samples: 0, ground: true, background_rgb: [0.6, 0.7, 0.8]}
    target: {radius: 0.01, rgba: [0.1, 0.2, 1, 1], body: true, collide: false}
    initial: {arm_joint_2: 0.1}
components:
  arm:
    backend: sim
    kind: joint_group
    joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4, arm_joint_5, arm_joint_6, arm_joint_7]
    max_velocity: 1.0
  stereo:
    backend: sim
    kind: stereo_camera
    width: 64
    height: 48
    fx: 60
    fy: 60
    cx: 31.5
    cy: 23.5
    near: 0.05
    far: 10
  wrist:
    backend: sim
    kind: camera
    width: 32
    height: 24
    fx: 30
    fy: 30
    cx: 15.5
    cy: 11.5
    near: 0.05
    far: 10
)");
  static const TempDir recordings("reference_record");
  doc["record"] = (recordings.path() / "never_written").string();  // configure never records
  doc["backends"]["sim"]["urdf"] = test::kRigUrdf;
  doc["model"] = test::kRigUrdf;
  doc["attach"]["marker"] = YAML::Load("{parent: gripper_palm, xyz: [0, 0, 0.2], rpy: [0, 0, 0]}");
  doc["attach"]["marker"]["model"] = std::string(EYEHAND_ASSETS_DIR) + "/urdf/hand_marker.urdf";
  YAML::Node camera = doc["components"]["stereo"];
  YAML::Node mono = doc["components"]["wrist"];
  if (variant > 0) {
    camera["mount"] = YAML::Load(variant == 1 ? "{link: world, xyz: [1, 0, 1], look_at: [0, 0, 1], up: [0, 0, 1]}"
                                              : "{link: world, xyz: [1, 0, 1], rpy: [0, 1.57, 0]}");
    camera["baseline"] = 0.1;
    mono["mount"] = YAML::Load(variant == 1 ? "{link: hand_led, xyz: [0, 0, 0.1], look_at: [1, 0, 0.1]}"
                                            : "{link: hand_led, xyz: [0, 0, 0.1], rpy: [0, 0, 0]}");
  } else {
    camera["left_frame"] = "camera_left_optical_frame";
    camera["right_frame"] = "camera_right_optical_frame";
    mono["frame"] = "camera_optical_frame";
  }
  return doc;
}

// What the parser says it knows in `section` of `doc`: an unknown key is put there and
// the rig is parsed and configured.
std::set<std::string> known_in(YAML::Node doc, const std::string& section) {
  YAML::Node node = doc;
  for (const auto& part : split_dots(section)) node.reset(node[part]);  // reset: operator= would overwrite
  node["zz_not_a_key"] = 1;
  try {
    Rig rig(parse_rig_config(emit_yaml(doc), "reference.yaml", "."));
    rig.configure();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    const std::string expected_key = (section.empty() ? "" : section + ".") + "zz_not_a_key";
    EXPECT_NE(what.find(expected_key + ": unknown key"), std::string::npos) << what;
    std::smatch m;
    const std::regex known(R"(known here: ([^)]*)\))");
    std::set<std::string> out;
    if (std::regex_search(what, m, known)) {
      std::stringstream list(m[1]);
      for (std::string k; std::getline(list, k, ',');) out.insert(k.substr(k.find_first_not_of(' ')));
    }
    return out;
  }
  ADD_FAILURE() << "an unknown key in '" << section << "' was accepted";
  return {};
}

TEST(RigFileReference, TheTableAndTheParserKnowTheSameKeys) {
  ASSERT_GT(documented_keys().size(), 40u) << "the table in docs/rig-file-reference.md was not found";
  const std::vector<std::string> sections = {"",
                                             "base",
                                             "scene",
                                             "scene.floor",
                                             "scene.objects.crate",
                                             "fixed_joints.head_post_joint",
                                             "experiments",
                                             "experiments.arm",
                                             "experiments.arm.stage1",
                                             "experiments.arm.stage2",
                                             "experiments.gaze",
                                             "experiments.hand_marker",
                                             "experiments.target_marker",
                                             "experiments.pointing",
                                             "attach.marker",
                                             "backends.sim",
                                             "backends.sim.physics",
                                             "backends.sim.render",
                                             "backends.sim.target",
                                             "components.arm",
                                             "components.stereo",
                                             "components.stereo.mount",
                                             "components.wrist",
                                             "components.wrist.mount"};
  for (const std::string& section : sections) {
    std::set<std::string> known;
    for (int variant : {0, 1, 2}) {
      if (section.size() > 6 && section.substr(section.size() - 6) == ".mount" && variant == 0) continue;
      const std::set<std::string> k = known_in(full_rig(variant), section);
      known.insert(k.begin(), k.end());
    }
    const std::set<std::string> documented = documented_in(section);
    for (const auto& k : known) EXPECT_TRUE(documented.count(k)) << "'" << section << "." << k << "' is not in the table";
    for (const auto& k : documented) {
      EXPECT_TRUE(known.count(k)) << "the table lists '" << section << "." << k << "', which the parser does not know";
    }
  }
}

}  // namespace
}  // namespace eyehand::rig::testing
