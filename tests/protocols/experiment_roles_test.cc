// The rig's roles (experiments:) against the rig: bad roles are errors that name the key
// at fault; the gaze signs come from the chain's geometry relative to the optical frame,
// so a chain whose parent frame is y-up fixates too; and the protocols' source names
// none of our robot's parts.
#include "tools/protocols/experiment_roles.h"

#include "model/kinematics.h"
#include "rig/rig.h"
#include "rig/rig_config.h"
#include "tests/assets.h"
#include "tests/protocols/shipped_robot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cctype>
#include <sstream>
#include <string>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

// A mock rig (no renderer, no physics) on eyehand's URDF, with `experiments` as its roles.
std::unique_ptr<rig::Rig> mock_rig(const std::string& experiments) {
  const std::string yaml = "name: roles\nmodel: " + test::kRigUrdf +
                           "\ncomponents:\n  arm: {backend: mock}\n  head: {backend: mock}\n  stereo: {backend: mock}\n" +
                           experiments;
  auto rig = std::make_unique<rig::Rig>(rig::parse_rig_config(yaml, "roles.yaml", "."));
  rig->configure();
  return rig;
}

const std::string kGoodRoles = R"(experiments:
  arm: {joints: [arm_joint_2, arm_joint_4]}
  gaze: {pan: head_pan_joint, tilt: head_tilt_joint, optical_frame: camera_optical_frame}
  hand_marker: {link: hand_led}
)";

// The ConfigError resolve_roles throws for `experiments`: its key, and that it points at
// the file and line.
std::string error_key(const std::string& experiments, std::string* message = nullptr) {
  auto rig = mock_rig(experiments);
  try {
    resolve_roles(*rig);
  } catch (const rig::ConfigError& e) {
    if (message) *message = e.what();
    EXPECT_EQ(e.file(), "roles.yaml");
    EXPECT_GT(e.line(), 0);
    return e.key();
  }
  ADD_FAILURE() << "no error for\n" << experiments;
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ExperimentRoles, OursResolveToThePapersJointsAndTheRigsSigns) {
  auto rig = mock_rig(kGoodRoles);
  const RigRoles r = resolve_roles(*rig);
  EXPECT_EQ(r.joints.joint0, "arm_joint_2");
  EXPECT_EQ(r.joints.tilt_joint, "head_tilt_joint");
  // The URDF's pan about +z, tilt about -y (assets/README.md): the paper's formulas as they are.
  EXPECT_EQ(r.signs.pan_sign, 1.0);
  EXPECT_EQ(r.signs.tilt_sign, 1.0);
  // The marker's radius from the link's sphere (the URDF's 12 mm LED).
  EXPECT_DOUBLE_EQ(r.marker_radius_m, 0.012);
  // No ranges given: the middle half of the joints' limits, the start in the middle.
  const rig::JointSpec& j0 = rig->arm().spec().joints[rig->arm().spec().index("arm_joint_2")];
  EXPECT_DOUBLE_EQ(r.stage1.lower[0], j0.lower + 0.25 * (j0.upper - j0.lower));
  EXPECT_DOUBLE_EQ(r.stage1_start[0], 0.5 * (j0.lower + j0.upper));
}

TEST(ExperimentRoles, AMissingJointIsAnErrorNamingTheKey) {
  std::string message;
  EXPECT_EQ(error_key(replaced(kGoodRoles, "arm_joint_4]", "no_such_joint]"), &message), "experiments.arm.joints");
  EXPECT_NE(message.find("no_such_joint"), std::string::npos) << message;
  EXPECT_EQ(error_key(replaced(kGoodRoles, "tilt: head_tilt_joint", "tilt: no_such_joint")), "experiments.gaze.tilt");
}

TEST(ExperimentRoles, AGazeChainThatDoesNotMoveTheCamerasIsAnErrorNamingTheKey) {
  // Two arm joints as the gaze: they move the hand, not the head's cameras.
  std::string message;
  EXPECT_EQ(error_key(replaced(kGoodRoles, "gaze: {pan: head_pan_joint, tilt: head_tilt_joint",
                               "gaze: {group: arm, pan: arm_joint_1, tilt: arm_joint_3"),
                      &message),
            "experiments.gaze.pan");
  EXPECT_NE(message.find("does not move the cameras"), std::string::npos) << message;
}

TEST(ExperimentRoles, AMarkerOnNoLinkIsAnErrorNamingTheKey) {
  std::string message;
  EXPECT_EQ(error_key(replaced(kGoodRoles, "link: hand_led", "link: no_such_link"), &message),
            "experiments.hand_marker.link");
  EXPECT_NE(message.find("no_such_link"), std::string::npos) << message;
  // A marker the experiment joints do not move cannot be reached for.
  EXPECT_EQ(error_key(replaced(kGoodRoles, "link: hand_led", "link: head_post")), "experiments.hand_marker.link");
}

TEST(ExperimentRoles, ParserRefusesBadValuesByKey) {
  const auto key_of = [](const std::string& experiments) -> std::string {
    try {
      mock_rig(experiments);
    } catch (const rig::ConfigError& e) {
      return e.key();
    }
    return "accepted";
  };
  EXPECT_EQ(key_of(replaced(kGoodRoles, "link: hand_led", "link: hand_led, color: purple")),
            "experiments.hand_marker.color");
  EXPECT_EQ(key_of(replaced(kGoodRoles, "link: hand_led", "link: hand_led, color: blue")),
            "experiments.hand_marker.color");
  EXPECT_EQ(key_of(replaced(kGoodRoles, "[arm_joint_2, arm_joint_4]", "[arm_joint_2]")), "experiments.arm.joints");
  EXPECT_EQ(key_of(replaced(kGoodRoles, "[arm_joint_2, arm_joint_4]}",
                            "[arm_joint_2, arm_joint_4], stage1: {lower: [0, 1], upper: [1, 0.5]}}")),
            "experiments.arm.stage1.upper");
  EXPECT_EQ(key_of(replaced(kGoodRoles, "optical_frame:", "optcal_frame:")), "experiments.gaze.optcal_frame");
  EXPECT_EQ(key_of(kGoodRoles), "accepted");
}

TEST(GazeSigns, FromTheAxesInTheOpticalFrame) {
  // Optical frame: x right, y down, z forward. Up is -y, right is +x.
  EXPECT_EQ(gaze_signs({0, -1, 0}, {1, 0, 0}).pan_sign, 1.0);   // pan about up: + turns left
  EXPECT_EQ(gaze_signs({0, 1, 0}, {1, 0, 0}).pan_sign, -1.0);   // about down: + turns right
  EXPECT_EQ(gaze_signs({0, -1, 0}, {1, 0, 0}).tilt_sign, 1.0);  // tilt about right: + turns up
  EXPECT_EQ(gaze_signs({0, -1, 0}, {-1, 0, 0}).tilt_sign, -1.0);
  EXPECT_THROW(gaze_signs({0, -1, 0}, {0, -1, 0.1}), std::invalid_argument);  // parallel
  EXPECT_THROW(gaze_signs({0, 0, 1}, {1, 0, 0}), std::invalid_argument);      // along the line of sight
  EXPECT_THROW(gaze_signs({1, 0, 0}, {0, -1, 0}), std::invalid_argument);     // swapped
}

// A pan-tilt head whose pan joint's parent frame is y-up (as many URDFs of humanoids'
// necks are): its pan axis is "0 1 0" in that frame, vertical in the world. The teacher's
// fixating posture must put a point on the optical axis, which forward kinematics checks.
TEST(GazeSigns, AChainWithAYUpParentFixates) {
  const std::string urdf = R"(<robot name="yup">
  <link name="base"/>
  <link name="neck"/><link name="pan_link"/><link name="tilt_link"/><link name="eye"/>
  <link name="upper"/><link name="lower"/><link name="tip"/>
  <joint name="neck_fixed" type="fixed"><parent link="base"/><child link="neck"/>
    <origin xyz="0 0 1.5" rpy="1.5707963267948966 0 0"/></joint>
  <joint name="yaw" type="revolute"><parent link="neck"/><child link="pan_link"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="pitch" type="revolute"><parent link="pan_link"/><child link="tilt_link"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="eye_fixed" type="fixed"><parent link="tilt_link"/><child link="eye"/>
    <origin rpy="3.141592653589793 0 0"/></joint>
  <joint name="a1" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <origin xyz="0.3 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="a2" type="revolute"><parent link="upper"/><child link="lower"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="a3" type="revolute"><parent link="lower"/><child link="tip"/><axis xyz="0 1 0"/>
    <origin xyz="0.3 0 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>)";
  // The eye: the neck frame (y up, z towards -world y) turned about x by pi: z looks along
  // world +y, y points down. Optical x is then world -x: the head looks along +y.
  auto robot = std::make_shared<const model::RobotModel>(model::parse_urdf(urdf, ".", "yup.urdf"));
  PointingTeacherConfig c;
  c.arm_joints = {"a1", "a2", "a3", "a1", "a2", "a3", "a1"};  // only the head matters here
  c.home_posture.assign(7, 0.0);
  c.reach_m = 0.6;
  c.reach_radius_m = 0.55;
  c.hand_link = "tip";
  c.shoulder_joint = "a2";
  c.pan_joint = "yaw";
  c.tilt_joint = "pitch";
  c.camera_frame = "eye";
  std::unique_ptr<PointingTeacher> teacher;
  ASSERT_NO_THROW(teacher = std::make_unique<PointingTeacher>(robot, c));
  for (const Eigen::Vector3d& point : {Eigen::Vector3d(0.4, 1.0, 1.7), Eigen::Vector3d(-0.5, 0.8, 1.1),
                                       Eigen::Vector3d(0.0, 1.2, 1.5)}) {
    const Eigen::Vector3d posture = teacher->fixating_head_posture(point);
    const Eigen::Vector3d in_eye = teacher->camera_pose(posture[0], posture[1]).inverse() * point;
    EXPECT_NEAR(in_eye.x(), 0.0, 1e-9) << point.transpose();
    EXPECT_NEAR(in_eye.y(), 0.0, 1e-9) << point.transpose();
    EXPECT_GT(in_eye.z(), 0.0);
  }
}

// C++ source without its // and /* */ comments (string literals are kept whole).
std::string without_comments(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"' || text[i] == '\'') {  // a string or character literal, escapes included
      const char quote = text[i];
      const std::size_t start = i;
      for (++i; i < text.size() && text[i] != quote; ++i)
        if (text[i] == '\\') ++i;
      out += text.substr(start, i - start + 1);
    } else if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
      out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i);
      if (i == std::string::npos) break;
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

// Whether `code` has `word` not inside a longer identifier (before it; after it too when
// `whole`).
bool names_word(const std::string& code, const std::string& word, bool whole) {
  const auto identifier = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t at = code.find(word); at != std::string::npos; at = code.find(word, at + 1)) {
    const bool starts = at == 0 || !identifier(code[at - 1]);
    const bool ends = !whole || at + word.size() == code.size() || !identifier(code[at + word.size()]);
    if (starts && ends) return true;
  }
  return false;
}

// The done-when of "every experiment on any robot": no name of our robot's parts in the
// protocols' code. Names are read from our URDF; those with an underscore are identifiers
// of ours (world, table and pedestal are words).
TEST(ExperimentRoles, TheProtocolsNameNoPartOfOurRobot) {
  const model::RobotModel robot = model::load_urdf(test::kRigUrdf, {.package_roots = {}, .load_meshes = false});
  std::vector<std::string> names;
  for (const auto& l : robot.links) names.push_back(l.name);
  for (const auto& j : robot.joints) names.push_back(j.name);
  ASSERT_GT(names.size(), 40u);
  const fs::path dir = fs::path(EYEHAND_ASSETS_DIR) / ".." / "tools" / "protocols";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".cc" && ext != ".h") continue;
    ++files;
    std::ifstream in(entry.path());
    std::ostringstream s;
    s << in.rdbuf();
    const std::string code = without_comments(s.str());
    for (const auto& name : names) {
      if (name.find('_') == std::string::npos) continue;
      // The name itself, or its stem before a number ("arm_joint_" + std::to_string(i)).
      const std::size_t digits = name.find_last_not_of("0123456789");
      const bool numbered = digits + 1 < name.size() && name[digits] == '_';
      const std::string stem = numbered ? name.substr(0, digits + 1) : name;
      EXPECT_FALSE(names_word(code, stem, !numbered)) << entry.path().filename().string() << " names '" << name << "'";
    }
  }
  EXPECT_GT(files, 30);
}

}  // namespace
}  // namespace eyehand::protocols
