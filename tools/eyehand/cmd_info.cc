// eyehand info [--rig FILE] [--json]: what a rig's URDF holds (links, joints, masses),
// what the rig file makes of it (joint groups, home, base, scene objects) and the rig's
// cameras (intrinsics, baseline, where they are mounted).
#include "rig/backends/sim/sim_backend.h"
#include "rig/load.h"
#include "rig/rig_config.h"
#include "model/robot_model.h"
#include "model/rpy.h"
#include "sim/render/egl_context.h"
#include "sim/render/render_info.h"
#include "tools/eyehand/command.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace eyehand::cli {
namespace {

// The robot of a rig argument (a rig YAML, a bare URDF or a recording, as every command
// takes it): the URDF its simulated backend loads.
const char* type_name(model::JointType t) {
  switch (t) {
    case model::JointType::kFixed: return "fixed";
    case model::JointType::kRevolute: return "revolute";
    case model::JointType::kContinuous: return "continuous";
    case model::JointType::kPrismatic: return "prismatic";
  }
  return "?";
}

bool is_camera_frame(const std::string& name) {
  const std::string suffix = "_optical_frame";
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

nlohmann::json limit_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The rig's cameras (the stereo pair and mono cameras): intrinsics and mount as the
// backend publishes them when the rig runs in software only (simulator, recording,
// mock); a device's come from the device at configure, so `eyehand info` (which opens no
// device) names the component only. A simulated rig's are read from the description
// and the model (rig::describe_sim_cameras): info builds no physics world or renderer.
nlohmann::json cameras_json(const rig::RigConfig& config, const std::shared_ptr<const model::RobotModel>& model) {
  nlohmann::json out = nlohmann::json::array();
  bool software = true, simulated = true;
  for (const auto& c : config.components) {
    software = software && (c.backend == "sim" || c.backend == "replay" || c.backend == "mock");
    simulated = simulated && c.backend == "sim";
  }
  for (const auto& c : config.components) {
    if (c.kind == rig::ComponentKind::kJointGroup) continue;
    out.push_back({{"name", c.name}, {"kind", rig::component_kind_name(c.kind)}, {"backend", c.backend}});
  }
  if (!software || out.empty()) return out;
  if (simulated) {
    const auto described = rig::describe_sim_cameras(config, model);
    for (std::size_t i = 0; i < out.size() && i < described.size(); ++i) {
      const rig::SimCameraDescription& d = described[i];
      nlohmann::json& cam = out[i];
      cam["width"] = d.eye.width;
      cam["height"] = d.eye.height;
      cam["fx"] = d.eye.fx;
      cam["fy"] = d.eye.fy;
      cam["cx"] = d.eye.cx;
      cam["cy"] = d.eye.cy;
      cam["mount"] = d.mount;
      if (d.stereo) {
        cam["baseline_m"] = d.baseline;
        cam["left_frame"] = d.left_frame;
        cam["right_frame"] = d.right_frame;
      } else {
        cam["frame"] = d.frame;
      }
    }
    return out;
  }
  rig::Rig rig(config);
  rig.configure();
  const auto info = nlohmann::json::parse(rig.backend_info_json(), nullptr, false);
  for (nlohmann::json& cam : out) {
    const std::string name = cam["name"], backend = cam["backend"];
    const bool stereo = cam["kind"] == rig::component_kind_name(rig::ComponentKind::kStereoCamera);
    const rig::CameraSpec spec = stereo ? rig.stereo().spec().eye() : rig.camera(name).spec();
    cam["width"] = spec.width;
    cam["height"] = spec.height;
    cam["fx"] = spec.fx;
    cam["fy"] = spec.fy;
    cam["cx"] = spec.cx;
    cam["cy"] = spec.cy;
    if (stereo) cam["baseline_m"] = rig.stereo().spec().baseline_m;
    if (!info.is_object() || !info.contains(backend)) continue;
    const auto& b = info[backend];
    if (stereo && b.contains("camera")) cam.update(b["camera"]);
    if (!stereo && b.contains("cameras") && b["cameras"].contains(name)) cam.update(b["cameras"][name]);
  }
  rig.cleanup();
  return out;
}

// What the rig file makes of the robot: its groups (the joints it lists; otherwise the
// backend's defaults, known only once configured) and where the base is.
nlohmann::json pose_json(const Eigen::Isometry3d& t, rig::BaseMode mode) {
  // Rounding in the simulator's pose (base: auto) is no angle: no "-0.0000".
  const auto clean = [](Eigen::Vector3d v) { return Eigen::Vector3d(v.unaryExpr([](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; })); };
  const Eigen::Vector3d xyz = clean(t.translation()), rpy = clean(model::rpy_of(t.linear()));
  return {{"xyz", {xyz.x(), xyz.y(), xyz.z()}}, {"rpy", {rpy.x(), rpy.y(), rpy.z()}}, {"mode", rig::base_mode_name(mode)}};
}

nlohmann::json groups_json(const rig::RigConfig& config) {
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& c : config.components) {
    if (c.kind != rig::ComponentKind::kJointGroup) continue;
    nlohmann::json g = {{"name", c.name}, {"backend", c.backend}};
    if (c.params.has("joints")) g["joints"] = c.params.node()["joints"].as<std::vector<std::string>>(std::vector<std::string>{});
    groups.push_back(g);
  }
  return groups;
}

// base: auto is the simulator's choice (the robot's lowest collision point on the floor at
// its start posture), so only then is the rig configured; otherwise the file's pose.
nlohmann::json base_json(const rig::RigConfig& config) {
  if (config.base_mode != rig::BaseMode::kAuto) return pose_json(config.base, config.base_mode);
  rig::Rig rig(config);
  rig.configure();
  nlohmann::json base = pose_json(rig.config().base, config.base_mode);
  rig.cleanup();
  return base;
}

int run_info(const std::string& rig, bool json) {
  const rig::RigConfig config = rig::rig_config_for(rig);
  const auto shared_model = std::make_shared<const model::RobotModel>(rig::load_model(config));
  const model::RobotModel& model = *shared_model;
  const nlohmann::json cameras = cameras_json(config, shared_model);
  const nlohmann::json groups = groups_json(config), base = base_json(config);
  nlohmann::json home = nlohmann::json::object();
  for (const auto& [joint, q] : config.home) home[joint] = q;
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : config.scene.objects) {
    const Eigen::Vector3d p = o.world_T_object.translation();
    objects.push_back({{"name", o.name}, {"shape", rig::shape_name(o.shape)}, {"xyz", {p.x(), p.y(), p.z()}}, {"mass_kg", o.mass},
                       {"collide", o.collide}});
  }
  double total_mass = 0;
  for (const auto& l : model.links) total_mass += l.inertial ? l.inertial->mass : 0.0;

  if (json) {
    nlohmann::json out;
    out["name"] = model.name;
    out["source"] = model.source_file.string();
    out["root_link"] = model.links[model.root_link].name;
    out["attachments"] = nlohmann::json::array();  // the rig file's attach:, in order
    for (const auto& a : config.attachments)
      out["attachments"].push_back({{"name", a.name}, {"source", a.urdf.string()}, {"parent", a.parent}});
    out["total_mass_kg"] = total_mass;
    for (const auto& l : model.links) {
      out["links"].push_back({{"name", l.name},
                              {"mass_kg", l.inertial ? l.inertial->mass : 0.0},
                              {"visuals", l.visuals.size()},
                              {"collisions", l.collisions.size()}});
      if (is_camera_frame(l.name)) out["optical_frames"].push_back(l.name);
    }
    for (const auto& j : model.joints) {
      const bool prismatic = j.type == model::JointType::kPrismatic;
      out["joints"].push_back({{"name", j.name},
                               {"type", type_name(j.type)},
                               {"parent", model.links[j.parent_link].name},
                               {"child", model.links[j.child_link].name},
                               {"lower", j.movable() ? limit_json(j.lower) : nullptr},
                               {"upper", j.movable() ? limit_json(j.upper) : nullptr},
                               {"units", prismatic ? "m" : "rad"},
                               {"effort", j.effort},
                               {"velocity", j.velocity},
                               {"damping", j.damping}});
    }
    for (const char* key : {"links", "joints", "optical_frames"}) {
      if (!out.contains(key)) out[key] = nlohmann::json::array();  // the same keys for every robot
    }
    out["cameras"] = cameras;
    out["groups"] = groups;
    out["home"] = home;
    out["base"] = base;
    out["floor_collides"] = config.scene.floor.collide;
    out["objects"] = objects;
    std::cout << out.dump(2) << "\n";
    return 0;
  }

  std::printf("robot %s (%s)\n", model.name.c_str(), model.source_file.string().c_str());
  for (const auto& a : config.attachments)
    std::printf("  with %s (%s) on %s\n", a.name.c_str(), a.urdf.string().c_str(), a.parent.c_str());
  std::printf("\n%-32s %10s %8s %10s\n", "link", "mass (kg)", "visuals", "collisions");
  for (const auto& l : model.links) {
    std::printf("%-32s %10.3f %8zu %10zu\n", l.name.c_str(), l.inertial ? l.inertial->mass : 0.0, l.visuals.size(),
                l.collisions.size());
  }
  std::printf("total mass %.3f kg\n", total_mass);
  std::printf("\n%-32s %-10s %-24s %18s %10s %10s\n", "joint", "type", "child", "limits", "effort", "velocity");
  for (const auto& j : model.joints) {
    char limits[64] = "";
    if (j.type == model::JointType::kRevolute) {
      std::snprintf(limits, sizeof limits, "[%.1f, %.1f] deg", j.lower * 180 / M_PI, j.upper * 180 / M_PI);
    } else if (j.type == model::JointType::kPrismatic) {
      std::snprintf(limits, sizeof limits, "[%.1f, %.1f] mm", j.lower * 1e3, j.upper * 1e3);
    } else if (j.type == model::JointType::kContinuous) {
      std::snprintf(limits, sizeof limits, "unlimited");
    }
    std::printf("%-32s %-10s %-24s %18s %10.1f %10.2f\n", j.name.c_str(), type_name(j.type),
                model.links[j.child_link].name.c_str(), limits, j.effort, j.velocity);
  }
  std::printf("\noptical frames in the URDF:");
  bool any = false;
  for (const auto& l : model.links) {
    if (is_camera_frame(l.name)) {
      std::printf(" %s", l.name.c_str());
      any = true;
    }
  }
  std::printf("%s\n", any ? "" : " none");
  std::printf("\njoint groups of the rig:%s\n", groups.empty() ? " none" : "");
  for (const auto& g : groups) {
    std::string joints;
    for (const auto& j : g.value("joints", nlohmann::json::array())) joints += (joints.empty() ? "" : ", ") + j.get<std::string>();
    std::printf("  %s (backend %s): %s\n", g["name"].get<std::string>().c_str(), g["backend"].get<std::string>().c_str(),
                joints.empty() ? "the backend's default joints (known when the rig is configured)" : joints.c_str());
  }
  std::printf("\nhome (rig file):%s\n", config.home.empty() ? " none (the experiments' own home)" : "");
  for (const auto& [joint, q] : config.home) std::printf("  %s = %.4f\n", joint.c_str(), q);
  const auto& b = base;
  std::printf("\nbase: %s, xyz [%.4f, %.4f, %.4f] m, rpy [%.4f, %.4f, %.4f] rad%s\n", b["mode"].get<std::string>().c_str(),
              b["xyz"][0].get<double>(), b["xyz"][1].get<double>(), b["xyz"][2].get<double>(), b["rpy"][0].get<double>(),
              b["rpy"][1].get<double>(), b["rpy"][2].get<double>(),
              config.base_mode == rig::BaseMode::kAuto ? " (the height the simulator chose)" : "");
  std::printf("floor: %s\n", config.scene.floor.collide ? "collides" : "drawn only");
  std::printf("scene objects:%s\n", objects.empty() ? " none" : "");
  for (const auto& o : objects) {
    std::printf("  %s: %s at [%.3f, %.3f, %.3f] m, %s%s\n", o["name"].get<std::string>().c_str(), o["shape"].get<std::string>().c_str(),
                o["xyz"][0].get<double>(), o["xyz"][1].get<double>(), o["xyz"][2].get<double>(),
                o["mass_kg"].get<double>() > 0 ? (std::to_string(o["mass_kg"].get<double>()) + " kg").c_str() : "static",
                o["collide"].get<bool>() ? "" : ", touching nothing");
  }
  std::printf("\ncameras of the rig:%s\n", cameras.empty() ? " none" : "");
  for (const auto& c : cameras) {
    const bool stereo = c["kind"] == rig::component_kind_name(rig::ComponentKind::kStereoCamera);
    std::printf("  %s (%sbackend %s)", c["name"].get<std::string>().c_str(), stereo ? "" : "mono camera, ",
                c["backend"].get<std::string>().c_str());
    if (c.contains("width")) {
      std::printf(": %dx%d px, fx %.1f fy %.1f, cx %.1f cy %.1f", c["width"].get<int>(), c["height"].get<int>(),
                  c["fx"].get<double>(), c["fy"].get<double>(), c["cx"].get<double>(), c["cy"].get<double>());
      if (stereo) std::printf(", baseline %.4f m", c["baseline_m"].get<double>());
    } else {
      std::printf(": intrinsics come from the device when the rig is configured");
    }
    if (c.contains("mount")) std::printf(", %s", c["mount"].get<std::string>().c_str());
    std::printf("\n");
  }
  return 0;
}

// The EGL devices and the context a rig's renderer gets: through the rig's own sim
// backend when it has one (its render.device), else the default device.
int run_renderer_info(const std::string& rig_arg, bool json) {
  const rig::RigConfig config = rig::rig_config_for(rig_arg);
  bool sim = false;
  for (const auto& c : config.components) sim = sim || c.backend == "sim";
  nlohmann::json render;
  if (sim) {
    rig::Rig rig(config);
    rig.configure();
    const auto info = nlohmann::json::parse(rig.backend_info_json());
    rig.cleanup();
    if (info.contains("sim") && info["sim"].contains("render")) render = info["sim"]["render"];
    if (render.contains("error")) throw std::runtime_error(render["error"].get<std::string>());
  }
  if (render.is_null()) render = render::render_info();
  const auto devices = render::egl_devices();
  if (json) {
    nlohmann::json out;
    out["devices"] = nlohmann::json::array();
    for (const auto& d : devices)
      out["devices"].push_back({{"index", d.index},
                                {"software", d.software},
                                {"drm_file", d.drm_file},
                                {"name", d.name},
                                {"extensions", d.extensions}});
    out["render"] = render;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("EGL devices:\n%s", render::egl_device_list(devices).c_str());
  std::printf("render device %s: %s, %s\n", render["device_requested"].get<std::string>().c_str(),
              render["egl_device"].get<std::string>().c_str(), render["egl_platform"].get<std::string>().c_str());
  std::printf("GL vendor:   %s\nGL renderer: %s\nGL version:  %s\n", render["gl_vendor"].get<std::string>().c_str(),
              render["gl_renderer"].get<std::string>().c_str(), render["gl_version"].get<std::string>().c_str());
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND("info", "list a rig's links, joints, limits, masses and cameras",
                         [](CLI::App& app) -> std::function<int()> {
                           auto rig = std::make_shared<std::string>(default_rig_path());
                           auto json = std::make_shared<bool>(false);
                           auto renderer = std::make_shared<bool>(false);
                           app.add_option("--rig", *rig,
                                          "rig description (YAML; its sim backend's URDF is listed), a URDF, or a recording")
                               ->capture_default_str();
                           app.add_flag("--json", *json, "print JSON instead of tables");
                           app.add_flag("--renderer", *renderer,
                                        "the EGL devices and the renderer the rig gets (its render.device, or "
                                        "EYEHAND_RENDER_DEVICE): GL vendor, renderer and version");
                           return [rig, json, renderer] {
                             return *renderer ? run_renderer_info(*rig, *json) : run_info(*rig, *json);
                           };
                         });

}  // namespace eyehand::cli
