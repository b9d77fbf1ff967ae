#include "rig/load.h"

#include "rig/recording.h"

#include <sstream>

namespace eyehand::rig {

RigConfig replay_rig_config(const std::filesystem::path& recording_dir) {
  RecordingReader reader(recording_dir);  // refuses incomplete recordings, says why
  const RecordingLayout& layout = reader.layout();
  std::ostringstream y;
  y << "name: \"replay of " << layout.rig_name << "\"\n"
    << "seed: " << layout.seed << "\n"
    << "tick: " << layout.tick_seconds << "\n"
    << "backends:\n  replay:\n    recording: \"" << std::filesystem::absolute(recording_dir).string() << "\"\n"
    << "components:\n";
  for (const auto& [name, spec] : layout.groups) y << "  " << name << ": {backend: replay, kind: joint_group}\n";
  if (!layout.camera.empty()) y << "  " << layout.camera << ": {backend: replay, kind: stereo_camera}\n";
  RigConfig cfg = parse_rig_config(y.str(), recording_dir.string() + " (replay)", recording_dir);
  cfg.model = layout.model;  // the recorded rig's robot, for kinematics and viewers
  // tick printed with default precision above; use the exact value.
  cfg.tick_seconds = layout.tick_seconds;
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
  const std::string ext = p.extension().string();
  if (ext == ".urdf" || ext == ".URDF") return default_sim_rig_config(p);
  return load_rig_config(p);
}

std::filesystem::path model_urdf(const RigConfig& config) {
  if (config.model.empty())
    throw std::runtime_error((config.source.empty() ? config.name : config.source) +
                             ": the rig names no robot model (a top-level model: with the URDF, or backends: sim: urdf:)");
  return config.model;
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
