// libFuzzer target: URDF text through the robot model, as `eyehand info` reads a rig's robot:
// our structural checks, urdfdom, the conversion into RobotModel, then kinematics built on it.
//
// Meshes are files, and only the XML is fuzzed: mesh references are resolved against a fixed
// folder made once (empty stand-ins for the shipped meshes under <tmp>/meshes, and a package
// eyehand_test_arm under <tmp>/packages), and are not read (ModelLoadOptions::load_meshes
// false), so a reference that resolves nowhere takes the loader's real "mesh not found" path.
//
// Contract checked: parse_urdf either returns a model or throws std::runtime_error whose message
// starts with the label; a model is one tree (links and joints refer to each other by valid
// indices, parents before children), every number in it is finite (the limits of continuous
// joints excepted), and forward kinematics and a Jacobian at the joints' clamped zero posture
// are finite. Anything else - a crash, a sanitizer report, another exception - is a finding.
#include "model/kinematics.h"
#include "model/robot_model.h"
#include "tests/fuzz/finding.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace {

using eyehand::fuzz::finding;

namespace fs = std::filesystem;
using namespace eyehand::model;

constexpr const char* kLabel = "fuzz-input.urdf";

// The folder mesh references resolve against, made once per process.
struct MeshFolder {
  fs::path root, urdf_dir, packages;
  MeshFolder() {
    std::string tmpl = (fs::temp_directory_path() / "eyehand_fuzz_urdf_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) finding("cannot create the mesh folder");
    root = tmpl;
    urdf_dir = root / "urdf";
    packages = root / "packages";
    for (const char* mesh : {"meshes/arm_base.obj", "meshes/arm_link_1.obj", "meshes/arm_link_2.obj", "meshes/arm_link_3.obj",
                             "meshes/arm_link_4.obj", "meshes/arm_link_5.obj", "meshes/arm_link_6.obj", "meshes/arm_link_7.obj",
                             "meshes/camera_bar.dae", "meshes/finger.stl", "meshes/gripper_palm.dae", "meshes/head_post.obj",
                             "meshes/pedestal.obj", "meshes/ptu_base.obj", "meshes/ptu_pan.obj", "meshes/table.obj",
                             "meshes/forearm.stl", "packages/eyehand_test_arm/meshes/upper_arm.obj",
                             "packages/eyehand_test_arm/meshes/wrist.stl"}) {
      fs::create_directories((root / mesh).parent_path());
      std::ofstream(root / mesh).put('\n');
    }
    fs::create_directories(urdf_dir);
    // Package lookups consult the environment too: keep them to the folder above.
    unsetenv("EYEHAND_PACKAGE_PATH");
    unsetenv("ROS_PACKAGE_PATH");
  }
  ~MeshFolder() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

bool finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

void check_model(const RobotModel& m) {
  const int links = static_cast<int>(m.links.size()), joints = static_cast<int>(m.joints.size());
  if (links == 0) finding("a model without links");
  if (m.root_link != 0 || m.links[0].parent_joint != -1) finding("the root link is not first or has a parent");
  if (joints != links - 1) finding("a tree has one joint fewer than links");
  for (int j = 0; j < joints; ++j) {
    const Joint& joint = m.joints[j];
    if (joint.parent_link < 0 || joint.parent_link >= links || joint.child_link <= 0 || joint.child_link >= links)
      finding("a joint names a link out of range", joint.name);
    if (joint.parent_link >= joint.child_link) finding("a parent link after its child", joint.name);
    if (m.links[joint.child_link].parent_joint != j) finding("a child link does not point back to its joint", joint.name);
    if (!finite(joint.origin) || !joint.axis.allFinite()) finding("a joint origin or axis is not finite", joint.name);
    if (joint.type != JointType::kContinuous && !(std::isfinite(joint.lower) && std::isfinite(joint.upper)))
      finding("a limited joint has a non-finite limit", joint.name);
    if (!std::isfinite(joint.effort) || !std::isfinite(joint.velocity) || !std::isfinite(joint.damping) ||
        !std::isfinite(joint.friction))
      finding("a joint has a non-finite effort, velocity, damping or friction", joint.name);
  }
  for (const Link& l : m.links) {
    if (l.inertial && (!std::isfinite(l.inertial->mass) || !l.inertial->inertia.allFinite() || !finite(l.inertial->origin)))
      finding("a link's inertial is not finite", l.name);
    for (const Visual& v : l.visuals) {
      if (!finite(v.origin)) finding("a visual origin is not finite", l.name);
      if (v.material && !v.material->rgba.allFinite()) finding("a material colour is not finite", l.name);
    }
    for (const Collision& c : l.collisions) {
      if (!finite(c.origin)) finding("a collision origin is not finite", l.name);
    }
  }
}

void check_kinematics(RobotModel model) {
  const Kinematics kin(std::make_shared<const RobotModel>(std::move(model)));
  const Eigen::VectorXd q = kin.clamp(Eigen::VectorXd::Zero(kin.dof()));
  for (const auto& pose : kin.link_poses(q)) {
    if (!finite(pose)) finding("forward kinematics gave a non-finite pose");
  }
  const int last = static_cast<int>(kin.model().links.size()) - 1;
  if (!kin.jacobian(q, last, Eigen::Vector3d::Zero()).allFinite()) finding("a non-finite Jacobian");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const MeshFolder folder;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  ModelLoadOptions options;
  options.package_roots = {folder.packages};
  options.load_meshes = false;
  try {
    RobotModel model = parse_urdf(xml, folder.urdf_dir, kLabel, options);
    check_model(model);
    check_kinematics(std::move(model));
  } catch (const std::runtime_error& e) {
    if (std::string_view(e.what()).substr(0, std::string_view(kLabel).size() + 2) != std::string(kLabel) + ": ")
      finding("error message does not start with the label:", e.what());
  } catch (const std::exception& e) {
    finding("undocumented exception:", e.what());
  }
  return 0;
}
