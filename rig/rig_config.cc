#include "rig/rig_config.h"

#include "model/input_file.h"
#include "model/rpy.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace eyehand::rig {

namespace {

bool default_kind(const std::string& name, ComponentKind& kind) {
  if (name == "arm" || name == "head" || name == "gripper") {
    kind = ComponentKind::kJointGroup;
    return true;
  }
  if (name == "stereo") {
    kind = ComponentKind::kStereoCamera;
    return true;
  }
  if (name == "camera") {
    kind = ComponentKind::kCamera;
    return true;
  }
  return false;
}

// {xyz: [x, y, z], rpy: [r, p, y]}, either key optional (0); URDF's rpy convention.
Eigen::Isometry3d read_pose(const Params& p) {
  const Eigen::Vector3d xyz = p.get_vector3("xyz", Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy = p.get_vector3("rpy", Eigen::Vector3d::Zero());
  p.finish();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = model::rpy_rotation(rpy);
  t.translation() = xyz;
  return t;
}

// A name that may become part of a file or folder name (recordings name their files by
// group) and is echoed in messages: printable, no path separator, not "." or "..".
std::string name_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > 100) return "is longer than 100 characters";
  if (name == "." || name == ".." || name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
    return "'" + model::quote_for_message(name) + "' cannot be a name: no '/', '\\', '.' or '..'";
  for (const unsigned char c : name)
    if (c < 0x20 || c == 0x7f) return "'" + model::quote_for_message(name) + "' holds a control character";
  return "";
}

// The joints a component lists itself (`joints:` as a list, or as a map keyed by joint
// as the device backends take it); empty when it leaves them to its backend.
std::vector<std::string> listed_joints(const Params& component) {
  std::vector<std::string> out;
  if (!component.has("joints")) return out;
  const YAML::Node joints = component.node()["joints"];
  if (joints.IsSequence()) {
    for (const auto& j : joints)
      if (j.IsScalar()) out.push_back(j.Scalar());
  } else if (joints.IsMap()) {
    for (const auto& j : joints)
      if (j.first.IsScalar()) out.push_back(j.first.Scalar());
  }
  return out;
}

// attach: NAME: {model: URDF, parent: LINK | world, xyz, rpy}; the pose as read_pose.
model::Attachment read_attachment(const Params& attach, const std::string& name) {
  const Params p = attach.section(name);
  model::Attachment a;
  a.name = name;
  a.label = p.file() + ":" + std::to_string(p.line()) + ": " + p.path();
  a.urdf = std::filesystem::absolute(p.require_path("model")).lexically_normal();
  a.parent = p.get<std::string>("parent", "world");
  if (a.parent.empty()) p.fail("parent", "is empty (a link of the model, or world)");
  const Eigen::Vector3d xyz = p.get_vector3("xyz", Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy = p.get_vector3("rpy", Eigen::Vector3d::Zero());
  p.finish();
  a.parent_T_root.linear() = model::rpy_rotation(rpy);
  a.parent_T_root.translation() = xyz;
  return a;
}

BaseMode read_base_mode(const Params& p, const std::string& key, const std::string& mode) {
  if (mode == "fixed") return BaseMode::kFixed;
  if (mode == "free") return BaseMode::kFree;
  if (mode == "auto") return BaseMode::kAuto;
  p.fail(key, "unknown mode '" + mode + "' (fixed, free, auto)");
}

// `base: fixed | free | auto`, or `base: {xyz, rpy, mode}`.
void read_base(const Params& root, RigConfig& cfg) {
  if (root.node()["base"].IsScalar()) {
    cfg.base_mode = read_base_mode(root, "base", root.require<std::string>("base"));
    return;
  }
  const Params base = root.section("base");
  cfg.base_mode = read_base_mode(base, "mode", base.get<std::string>("mode", "fixed"));
  cfg.base = read_pose(base);
}

}  // namespace

void RigConfig::validate() const {
  if (!(tick_seconds >= kMinTickSeconds && tick_seconds <= kMaxTickSeconds)) {
    throw std::invalid_argument("rig tick = " + std::to_string(tick_seconds) + " s must be in [1e-06, 10]");
  }
  if (!(stale_tolerance >= 0.0 && stale_tolerance <= kMaxStaleToleranceSeconds)) {
    throw std::invalid_argument("rig stale_tolerance = " + std::to_string(stale_tolerance) + " s must be in [0, " +
                                std::to_string(kMaxStaleToleranceSeconds) + "]");
  }
  int cameras = 0;
  for (const auto& c : components) cameras += c.kind == ComponentKind::kStereoCamera;
  if (cameras > 1) throw std::invalid_argument("a rig has at most one stereo camera, this one has " + std::to_string(cameras));
}

const ComponentConfig* RigConfig::find(const std::string& component) const {
  for (const auto& c : components) {
    if (c.name == component) return &c;
  }
  return nullptr;
}

RigConfig parse_rig_config(const std::string& yaml_text, const std::string& label,
                           const std::filesystem::path& base_dir) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(label, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  if (!doc.IsMap()) throw ConfigError(label, 1, "", "a rig description is a map with a 'components' key");
  check_unique_keys(doc, label);

  RigConfig cfg;
  cfg.source = label;
  cfg.base_dir = base_dir;
  cfg.text = yaml_text;
  cfg.root = Params(doc, label, "", base_dir);
  const Params& root = cfg.root;
  cfg.name = root.get<std::string>("name", cfg.name);
  if (const std::string problem = name_problem(cfg.name); !problem.empty()) root.fail("name", problem);
  cfg.seed = root.get<std::uint64_t>("seed", cfg.seed);
  cfg.tick_seconds = root.get_in<double>("tick", cfg.tick_seconds, kMinTickSeconds, kMaxTickSeconds, "s");
  cfg.stale_tolerance = root.get_in<double>("stale_tolerance", cfg.tick_seconds / 2, 0.0, kMaxStaleToleranceSeconds, "s");
  for (const auto& p : root.get<std::vector<std::string>>("plugin_path", {})) {
    std::filesystem::path dir(p);
    cfg.plugin_path.push_back(dir.is_relative() ? base_dir / dir : dir);
  }
  for (const auto& p : root.get<std::vector<std::string>>("package_path", {})) {
    std::filesystem::path dir(p);
    cfg.package_path.push_back(dir.is_relative() ? base_dir / dir : dir);
  }
  if (root.has("record")) cfg.record_dir = root.require_path("record");

  const Params backends = root.section("backends");
  if (backends.node().IsMap()) {
    for (const std::string& name : backends.keys("backend")) cfg.backends.emplace(name, backends.section(name));
  }
  // The model is the rig's; a sim backend that names a URDF too must name the same one.
  if (root.has("model")) cfg.model = std::filesystem::absolute(root.require_path("model")).lexically_normal();
  if (const auto sim = cfg.backends.find("sim"); sim != cfg.backends.end() && sim->second.has("urdf")) {
    const auto urdf = std::filesystem::absolute(sim->second.require_path("urdf")).lexically_normal();
    if (cfg.model.empty()) {
      cfg.model = urdf;
    } else if (urdf != cfg.model) {
      sim->second.fail("urdf", "names '" + urdf.string() + "', the rig's model: names '" + cfg.model.string() +
                                   "' (give the URDF once, as model:)");
    }
  }

  if (root.has("base")) read_base(root, cfg);
  if (root.has("scene")) cfg.scene = read_scene_config(root.section("scene"));
  if (root.has("attach")) {
    const Params attach = root.section("attach");
    if (cfg.model.empty()) root.fail("attach", "needs the rig's model: to attach to");
    for (const std::string& name : attach.keys("attachment")) cfg.attachments.push_back(read_attachment(attach, name));
    attach.finish();
  }
  if (root.has("fixed_joints")) {
    const Params fixed = root.section("fixed_joints");
    for (const std::string& joint : fixed.keys("joint")) cfg.fixed_joints.emplace_back(joint, read_pose(fixed.section(joint)));
    fixed.finish();
  }
  if (root.has("home")) {
    const Params home = root.section("home");
    for (const std::string& joint : home.keys("joint")) cfg.home.emplace_back(joint, home.require<double>(joint));
    home.finish();
    for (const auto& [joint, q] : cfg.home)
      if (!std::isfinite(q)) home.fail(joint, "is not a finite angle");
  }

  if (root.has("pointing_cube")) {
    const Params cube = root.section("pointing_cube");
    const RigConfig::Box box{cube.require_vector3("lo"), cube.require_vector3("hi")};
    cube.finish();
    for (int axis = 0; axis < 3; ++axis)
      if (!(box.lo[axis] < box.hi[axis]))
        cube.fail("hi", std::string("must exceed lo on every axis; on ") + "xyz"[axis] + ", lo " +
                            std::to_string(box.lo[axis]) + " m and hi " + std::to_string(box.hi[axis]) + " m");
    cfg.pointing_cube = box;
  }

  if (root.has("experiments")) cfg.experiments = parse_experiment_roles(root.section("experiments"));

  if (!root.has("components")) root.fail("components", "missing (a map from component name to its backend section)");
  const Params components = root.section("components");
  if (!components.node().IsMap() || components.node().size() == 0) {
    root.fail("components", "expected a map with at least one component");
  }
  std::map<std::string, std::string> group_of_joint;  // joint -> the group that listed it first
  for (const std::string& name : components.keys("component")) {
    ComponentConfig c;
    c.name = name;
    if (const std::string problem = name_problem(name); !problem.empty()) components.fail(name, "component name " + problem);
    c.params = components.section(c.name);
    if (!c.params.node().IsMap()) components.fail(c.name, "expected a map with a 'backend' key");
    c.backend = c.params.require<std::string>("backend");
    c.backend_line = c.params.line();
    for (auto k = c.params.node().begin(); k != c.params.node().end(); ++k) {
      if (k->first.Scalar() == "backend") c.backend_line = k->first.Mark().line + 1;
    }
    if (c.params.has("kind")) {
      const std::string kind = c.params.require<std::string>("kind");
      if (kind == "joint_group") c.kind = ComponentKind::kJointGroup;
      else if (kind == "stereo_camera") c.kind = ComponentKind::kStereoCamera;
      else if (kind == "camera") c.kind = ComponentKind::kCamera;
      else c.params.fail("kind", "unknown kind '" + kind + "' (joint_group, stereo_camera, camera)");
    } else if (!default_kind(c.name, c.kind)) {
      c.params.fail("kind", "missing: component '" + c.name +
                                "' is not one of arm, head, gripper, stereo, camera, so it needs kind: joint_group, stereo_camera or "
                                "camera");
    }
    if (c.kind == ComponentKind::kJointGroup) {
      // One joint, one group: a second listing would command it twice per tick.
      for (const std::string& joint : listed_joints(c.params)) {
        const auto [first, inserted] = group_of_joint.emplace(joint, c.name);
        if (inserted) continue;
        c.params.fail("joints", "'" + model::quote_for_message(joint) + "' is listed " +
                                    (first->second == c.name ? "twice in this group" : "in group '" + first->second + "' too") +
                                    ": each joint belongs to one group, once");
      }
    }
    cfg.components.push_back(std::move(c));
  }
  root.finish();
  try {
    cfg.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(label, components.line(), "components", e.what());
  }
  return cfg;
}

RigConfig load_rig_config(const std::filesystem::path& file) {
  std::string text;
  try {
    text = model::read_input_file(file, model::InputKind::kRigDescription);
  } catch (const model::InputError& e) {
    throw ConfigError(file.string(), 0, "", e.problem());
  }
  return parse_rig_config(text, file.string(), file.parent_path());
}

std::string emit_yaml(const YAML::Node& doc) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << doc;
  if (!out.good()) throw std::logic_error("YAML emitter: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace eyehand::rig
