// Every experiment on any robot: a copy of eyehand's URDF with every link and joint
// renamed (L00, L01, ... and J00, J01, ... in file order, so that no name of ours survives
// even as a substring), and a rig file mirroring the default one's with those names in its
// experiments: section, home: and initial posture. Both papers' protocols (train, reach,
// track, pointing reproduce) must give the same outputs on it as on the original, to the
// bit (timing and the run's own record aside): nothing in the protocols may find a part
// of the robot by our name for it. Release tree only (tools/test_sanitizers.sh): eight
// runs of the program.
#include "tests/tools/program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace eyehand::testing;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

// Replaces every `key: value` line's value (the first match of "    key: ").
void set_value(std::string& yaml, const std::string& key, const std::string& value) {
  const auto at = yaml.find("    " + key + ": ");
  ASSERT_NE(at, std::string::npos) << key;
  yaml.replace(at, yaml.find('\n', at) - at, "    " + key + ": " + value);
}

// The default rig, with its model by absolute path so that it runs from a scratch folder;
// `small`: with 320 x 240 eyes (the same field of view), where the hand-eye protocols run
// in a third of the time (the pointing ball, 6 mm, is too small to fixate there).
std::string rig_yaml(bool small) {
  std::string yaml = read_text(fs::path(EYEHAND_ASSETS_DIR) / "rigs" / "sim.yaml");
  if (small) {
    set_value(yaml, "width", "320");
    set_value(yaml, "height", "240");
    set_value(yaml, "fx", "343.1");
    set_value(yaml, "fy", "343.1");
    set_value(yaml, "cx", "159.5");
    set_value(yaml, "cy", "119.5");
  }
  const auto model = yaml.find("model: ../");
  EXPECT_NE(model, std::string::npos);
  yaml.replace(model, 10, "model: " + (fs::path(EYEHAND_ASSETS_DIR) / "").string());
  return yaml;
}

// The URDF with its links and joints renamed; `names` gets old -> new. Mesh paths made
// absolute. Materials keep their names (a material is no part of the robot's kinematics).
std::string renamed_urdf(std::map<std::string, std::string>& names) {
  std::string urdf = read_text(fs::path(EYEHAND_ASSETS_DIR) / "urdf" / "eyehand_rig.urdf");
  const std::regex element(R"(<(link|joint) name="([^"]+)\")");
  int links = 0, joints = 0;
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), element); it != std::sregex_iterator(); ++it) {
    char name[8];
    const bool link = (*it)[1] == "link";
    std::snprintf(name, sizeof name, "%c%02d", link ? 'L' : 'J', link ? links++ : joints++);
    names[(*it)[2]] = name;
  }
  EXPECT_GT(links, 20);
  EXPECT_GT(joints, 20);
  std::string out;
  const std::regex reference(R"(<(link|joint) name="([^"]+)\"|<(parent|child) link="([^"]+)\")");
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), reference); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += urdf.substr(last, m.position() - last);
    if (m[1].matched)
      out += "<" + m[1].str() + " name=\"" + names.at(m[2]) + "\"";
    else
      out += "<" + m[3].str() + " link=\"" + names.at(m[4]) + "\"";
    last = m.position() + m.length();
  }
  out += urdf.substr(last);
  const std::string meshes = "filename=\"../meshes/";
  for (auto at = out.find(meshes); at != std::string::npos; at = out.find(meshes, at))
    out.replace(at, meshes.size(), "filename=\"" + (fs::path(EYEHAND_ASSETS_DIR) / "meshes" / "").string());
  return out;
}

// `yaml` with every name of ours replaced by the renamed model's, and the simulator's
// built-in start posture for our robot written out, as any other robot's rig file states it.
std::string renamed_rig_yaml(std::string yaml, const std::map<std::string, std::string>& names, const fs::path& urdf) {
  // Longest names first, so that arm_joint_1 does not eat into a longer one.
  std::vector<std::pair<std::string, std::string>> order(names.begin(), names.end());
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  for (const auto& [from, to] : order) {
    const std::regex word("\\b" + from + "\\b");
    yaml = std::regex_replace(yaml, word, to);
  }
  const auto model = yaml.find("model: ");
  yaml.replace(model, yaml.find(' ', model + 7) - model, "model: " + urdf.string());
  // The simulator's start posture on eyehand's robot (rig/backends/sim/sim_backend.cc:
  // its built-in home and the joints mid-range), here stated by the rig file.
  const auto n = [&names](const char* joint) { return names.at(joint); };
  const std::string initial = "    initial:\n      " + n("arm_joint_3") + ": 1.5707963267948966\n      " +
                              n("arm_joint_6") + ": -0.52359877559829882\n      " + n("gripper_finger_left_joint") +
                              ": 0.02\n      " + n("gripper_finger_right_joint") + ": 0.02\n      " + n("arm_joint_2") +
                              ": -0.087266462599716474\n      " + n("arm_joint_4") + ": 1.2217304763960306\n      " +
                              n("head_tilt_joint") + ": -0.3490658503988659\n";
  const auto target = yaml.find("    target:");
  EXPECT_NE(target, std::string::npos);
  yaml.insert(target, initial);
  return yaml;
}

// Drops every "seconds" key (a learner's training time) anywhere in `j`.
void drop_seconds(nlohmann::json& j) {
  if (!j.is_object()) return;
  j.erase("seconds");
  for (auto& [key, value] : j.items()) drop_seconds(value);
}

// metrics.json without what may differ between two runs of the same experiment: time,
// memory, and the run's own record (its command line and paths).
nlohmann::json comparable_metrics(const fs::path& file) {
  nlohmann::json m = nlohmann::json::parse(read_text(file));
  for (const char* key : {"timing", "memory", "run"}) m.erase(key);
  drop_seconds(m);
  return m;
}

TEST(RenamedRobot, BothPapersGiveTheSameResultsToTheBit) {
  TempDir dir("renamed_robot");
  std::map<std::string, std::string> names;
  const fs::path urdf = dir.path() / "renamed.urdf";
  write_text(urdf, renamed_urdf(names));
  for (const bool small : {true, false}) {
    const std::string original = rig_yaml(small), tag = small ? "_small" : "";
    write_text(dir.path() / ("ours" + tag + ".yaml"), original);
    const std::string renamed = renamed_rig_yaml(original, names, urdf);
    write_text(dir.path() / ("renamed" + tag + ".yaml"), renamed);
    for (const char* name : {"arm_joint", "head_pan", "head_tilt", "hand_led", "camera_", "head_post", "gripper_"})
      ASSERT_EQ(renamed.find(name), std::string::npos) << name << " is still in\n" << renamed;
  }

  // Each command on both rigs: its outputs must be the same files, byte for byte (JSON
  // metrics without their timing and paths). Small sizes (600 samples: the training-data
  // sweep's 3 folds of 2 blocks of 100; 60 balls): enough for a part looked up in the
  // wrong place to change a bit somewhere, in seconds.
  struct Step {
    std::string command;                // {train} is filled in
    std::vector<std::string> files;     // compared byte for byte
    std::string metrics;                // compared as comparable_metrics
    bool small = true;                  // on the rigs with small eyes
  };
  const std::vector<Step> steps = {
      {"train --quick --stage1-samples 600 --stage2-origins 6 --stage2-samples 100",
       {"stage1/train_raw.csv", "stage1/network_he.ehn", "stage1/network_uniform.ehn", "stage2/train_raw.csv",
        "stage2/network_he.ehn", "stage2/network_uniform.ehn"},
       ""},
      {"reach --tests 2 --networks {train}", {"trials.csv", "reach.json"}, ""},
      {"track --ticks 60 --every 1000", {"tracking.csv"}, ""},
      {"pointing reproduce --quick --restarts 1 --samples 60", {"data/samples.csv"}, "metrics.json", false}};
  for (const Step& step : steps) {
    SCOPED_TRACE(step.command);
    fs::path outs[2];
    int k = 0;
    const std::string tag = step.small ? "_small" : "";
    for (const fs::path& rig : {dir.path() / ("ours" + tag + ".yaml"), dir.path() / ("renamed" + tag + ".yaml")}) {
      outs[k] = dir.path() / (step.command.substr(0, step.command.find(' ')) + "_" + rig.stem().string());
      std::string command = step.command;
      if (const auto at = command.find("{train}"); at != std::string::npos)
        command.replace(at, 7, quoted((dir.path() / ("train_" + rig.stem().string())).string()));
      const Result r = run(command + " --seed 7 --rig " + quoted(rig.string()) + " --out " + quoted(outs[k].string()));
      ASSERT_EQ(r.exit_code, 0) << r.output;
      ++k;
    }
    for (const std::string& file : step.files) {
      const std::string a = read_text(outs[0] / file), b = read_text(outs[1] / file);
      EXPECT_FALSE(a.empty()) << file;
      EXPECT_TRUE(a == b) << file << " differs";
    }
    if (!step.metrics.empty()) {
      const nlohmann::json a = comparable_metrics(outs[0] / step.metrics), b = comparable_metrics(outs[1] / step.metrics);
      EXPECT_EQ(a, b) << "first differences: " << nlohmann::json::diff(a, b).dump().substr(0, 2000);
    }
  }
}

}  // namespace
