#include "tools/twin/twin_rig_file.h"

#include "model/core/atomic_file.h"

#include <yaml-cpp/yaml.h>

namespace eyehand::twin {
namespace fs = std::filesystem;

namespace {
// RigConfig's paths are resolved against the rig file's folder already, but may be
// relative to the working folder: twin.yaml lives elsewhere.
std::string absolute_path(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }
}  // namespace

void write_twin_rig_file(const TwinRigFile& t, const fs::path& file) {
  const rig::RigConfig& c = t.source;
  YAML::Node root = c.text.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Clone(YAML::Load(c.text));
  if (c.text.empty()) {
    root["name"] = c.name;
    root["seed"] = c.seed;
    root["tick"] = c.tick_seconds;
  }
  root["name"] = c.name + "-twin";
  if (!c.model.empty()) root["model"] = absolute_path(c.model);
  for (const auto& a : c.attachments) root["attach"][a.name]["model"] = absolute_path(a.urdf);
  for (const auto& [key, paths] : {std::pair{"package_path", &c.package_path}, std::pair{"plugin_path", &c.plugin_path}}) {
    if (paths->empty()) continue;
    YAML::Node roots(YAML::NodeType::Sequence);
    for (const auto& p : *paths) roots.push_back(absolute_path(p));
    root[key] = roots;
  }
  // The twin's own rig records there when the source says so; one folder takes one
  // recording, so the rig file for the twin's users records nothing unless they add it.
  root.remove("record");

  YAML::Node backends(YAML::NodeType::Map);
  if (!t.ptu_port.empty()) {
    YAML::Node ptu;
    ptu["port"] = t.ptu_port.string();
    ptu["baud"] = t.ptu_baud;
    ptu["timeout"] = 0.25;
    backends["ptu"] = ptu;
  }
  if (!t.dynamixel_port.empty()) {
    YAML::Node dxl;
    dxl["port"] = t.dynamixel_port.string();
    dxl["baud"] = t.dynamixel_baud;
    dxl["timeout"] = 0.05;
    backends["dynamixel"] = dxl;
  }
  root["backends"] = backends;

  YAML::Node components(YAML::NodeType::Map);
  for (const auto& g : t.groups) {
    YAML::Node n;
    n["backend"] = g.ptu ? "ptu" : "dynamixel";
    YAML::Node joints(YAML::NodeType::Map);
    for (const auto& j : g.joints) {
      YAML::Node jn(YAML::NodeType::Map);
      if (!g.ptu) {
        jn["id"] = j.id;
        if (j.gear_ratio != 1.0) jn["gear_ratio"] = j.gear_ratio;
        if (j.prismatic) jn["prismatic"] = true;
      }
      if (j.max_velocity > 0) jn["max_velocity"] = j.max_velocity;
      // The unit's own ramp (PA/TA) shapes the twin's head: up to full speed within a
      // tick, as the simulated rig's step limit allows, rather than the unit's power-up
      // 2000 positions/s^2 (~1.8 rad/s^2), which a lab's rig file would raise too.
      if (g.ptu && j.max_velocity > 0) jn["acceleration"] = j.max_velocity / c.tick_seconds;
      joints[j.name] = jn;
    }
    n["joints"] = joints;
    components[g.name] = n;
  }
  YAML::Node cam;
  cam["backend"] = "opencv";
  cam["source"] = t.stream;
  cam["api"] = "ffmpeg";
  cam["ffmpeg_options"] = t.ffmpeg_options;
  cam["stamps"] = t.stamps.string();
  cam["calibration"] = t.calibration.string();
  cam["open_timeout"] = 10.0;
  cam["read_timeout"] = 1.0;
  components[t.camera] = cam;
  // Components the twin does not serve (none today: every one is a joint group or the
  // camera) would be lost here; the twin refuses such rigs before writing.
  root["components"] = components;

  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << root;
  if (!out.good()) throw std::runtime_error(file.string() + ": " + out.GetLastError());
  eyehand::write_file_atomic(file, "# Written by eyehand twin: " + (c.source.empty() ? std::string("a simulated rig") : c.source) +
                                   " served through the PTU, Dynamixel and camera protocols.\n" + out.c_str() + "\n");
}

}  // namespace eyehand::twin
