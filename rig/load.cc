#include "rig/load.h"

#include "rig/recording.h"

#include "model/home_posture.h"
#include "model/robot_model.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <fstream>

namespace eyehand::rig {

namespace {

bool looks_like_xml(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char c = 0;
  while (in.get(c)) {
    if (c == '\xef' || c == '\xbb' || c == '\xbf') continue;  // a UTF-8 byte-order mark
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '<';
  }
  return false;
}

}  // namespace

RigConfig default_sim_rig_config(const std::filesystem::path& urdf) {
  const std::string abs = std::filesystem::absolute(urdf).lexically_normal().string();
  model::ModelLoadOptions light;
  light.load_meshes = false;  // joint and link names are all this needs; the backend loads the meshes
  const model::RobotModel robot = model::load_urdf(urdf, light);
  YAML::Node doc;
  doc["name"] = "sim";
  doc["seed"] = 1;
  doc["backends"]["sim"]["urdf"] = abs;
  // The shipped rig's groups that this URDF has; a foreign robot gets one group, "arm",
  // of all its movable joints.
  YAML::Node components;
  for (const auto& group_joints : model::shipped_joint_groups()) {
    const std::string& group = group_joints.first;
    const std::vector<std::string> joints = model::shipped_group_joints(group, robot);
    if (joints.empty()) continue;
    components[group]["backend"] = "sim";
    for (const auto& j : joints) components[group]["joints"].push_back(j);
  }
  if (components.size() == 0 && !robot.movable_joints().empty()) {
    components["arm"]["backend"] = "sim";
    for (int j : robot.movable_joints()) components["arm"]["joints"].push_back(robot.joints[j].name);
  }
  // The URDF's optical frames when it has eyehand's, else a pair that sees the robot.
  components["stereo"]["backend"] = "sim";
  if (!robot.has_link("camera_left_optical_frame") || !robot.has_link("camera_right_optical_frame")) {
    components["stereo"]["mount"] = "auto";
  }
  doc["components"] = components;
  return parse_rig_config(emit_yaml(doc), urdf.string() + " (default simulated rig)",
                          std::filesystem::absolute(urdf).parent_path());
}

RigConfig replay_rig_config(const std::filesystem::path& recording_dir) {
  RecordingReader reader(recording_dir);  // refuses incomplete recordings, says why
  const RecordingLayout& layout = reader.layout();
  // Built as a YAML document, not text: names and paths with quotes, colons or line
  // breaks round-trip.
  YAML::Node doc;
  doc["name"] = "replay of " + layout.rig_name;
  doc["seed"] = layout.seed;
  doc["tick"] = layout.tick_seconds;
  doc["backends"]["replay"]["recording"] = std::filesystem::absolute(recording_dir).string();
  YAML::Node components;
  for (const auto& [name, spec] : layout.groups) {
    components[name]["backend"] = "replay";
    components[name]["kind"] = "joint_group";
  }
  if (!layout.camera.empty()) {
    components[layout.camera]["backend"] = "replay";
    components[layout.camera]["kind"] = "stereo_camera";
  }
  doc["components"] = components;
  RigConfig cfg = parse_rig_config(emit_yaml(doc), recording_dir.string() + " (replay)", recording_dir);
  cfg.model = layout.model;  // the recorded rig's robot, for kinematics and viewers
  cfg.attachments = layout.model_attachments;
  cfg.base = layout.model_base;
  cfg.fixed_joints = layout.model_fixed_joints;
  cfg.package_path = layout.model_package_path;
  cfg.tick_seconds = layout.tick_seconds;  // exact, whatever the emitter's precision
  return cfg;
}

RigConfig rig_config_for(const std::string& rig_arg) {
  const std::filesystem::path p(rig_arg);
  std::error_code ec;
  if (std::filesystem::is_directory(p, ec)) {
    if (std::filesystem::exists(p / "manifest.json")) return replay_rig_config(p);
    throw ConfigError(rig_arg, 0, "", "a folder given as a rig must be a recording (with manifest.json)");
  }
  if (!std::filesystem::exists(p, ec)) throw ConfigError(rig_arg, 0, "", "no such file");
  // By content, and by extension: a URDF saved as .xml is still XML, a rig description,
  // being a YAML map, never starts with '<', and a .urdf that is not XML is a broken URDF.
  if (looks_like_xml(p) || p.extension() == ".urdf") return default_sim_rig_config(p);
  return load_rig_config(p);
}

std::filesystem::path model_urdf(const RigConfig& config) {
  if (config.model.empty())
    throw std::runtime_error((config.source.empty() ? config.name : config.source) +
                             ": the rig names no robot model (a top-level model: with the URDF, or backends: sim: urdf:)");
  return config.model;
}

model::ModelAssembly model_assembly(const RigConfig& config) {
  model::ModelAssembly assembly;
  assembly.urdf = model_urdf(config);
  assembly.attachments = config.attachments;
  assembly.world_T_root = config.base;
  assembly.fixed_joints = config.fixed_joints;
  assembly.package_roots = config.package_path;
  return assembly;
}

model::RobotModel load_model(const RigConfig& config, bool with_meshes) {
  return model::load_model(model_assembly(config), with_meshes);
}

std::filesystem::path model_urdf(const std::string& rig_arg) { return model_urdf(rig_config_for(rig_arg)); }

std::unique_ptr<Rig> open_rig(const std::string& rig_arg) {
  auto rig = std::make_unique<Rig>(rig_config_for(rig_arg));
  rig->configure();
  return rig;
}

std::unique_ptr<Rig> open_rig(const std::string& rig_arg, std::uint64_t seed) {
  RigConfig cfg = rig_config_for(rig_arg);
  cfg.seed = seed;
  auto rig = std::make_unique<Rig>(std::move(cfg));
  rig->configure();
  return rig;
}

}  // namespace eyehand::rig
