#include "tools/serve/viewer_scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace eyehand::serve {

namespace {

using nlohmann::json;
using model::Geometry;

// Unlit grey for visuals without a material, as the renderer draws them
// (sim/render/scene_geometry.h), so the page and the rig's cameras agree.
const Eigen::Vector4d kDefaultRgba{0.7, 0.7, 0.7, 1.0};

template <typename T>
void append_bytes(std::string& out, const T* data, std::size_t count) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::size_t at = out.size();
  out.resize(at + count * sizeof(T));
  std::memcpy(out.data() + at, data, count * sizeof(T));
}

// The binary body of /api/mesh/N (layout in viewer_scene.h); the page reads it as typed
// arrays, which take the machine's byte order: little-endian on every machine we build for.
std::string mesh_bytes(const model::TriangleMesh& mesh, bool colours, bool uvs) {
  static_assert(sizeof(float) == 4);
  std::string out;
  for (const auto& p : mesh.positions) append_bytes(out, p.data(), 3);
  for (const auto& n : mesh.normals) append_bytes(out, n.data(), 3);
  if (colours) {
    for (const auto& c : mesh.colors) append_bytes(out, c.data(), 4);
  }
  if (uvs) {
    for (const auto& t : mesh.uvs) append_bytes(out, t.data(), 2);
  }
  append_bytes(out, mesh.indices.data(), mesh.indices.size());
  return out;
}

// An image file's bytes and the type a browser takes it as. Throws std::runtime_error
// naming the file when it cannot be read.
ViewerScene::File texture_file(const std::filesystem::path& image) {
  std::ifstream in(image, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw std::runtime_error("viewer: cannot read the texture " + image.string());
  std::string ext = image.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const char* type = ext == ".png" ? "image/png" : ext == ".jpg" || ext == ".jpeg" ? "image/jpeg"
                   : ext == ".bmp" ? "image/bmp" : ext == ".gif" ? "image/gif" : "application/octet-stream";
  return {type, bytes.str()};
}

// Visuals as the page builds them, every mesh once (by its triangles) in the scene's table.
class Visuals {
 public:
  explicit Visuals(ViewerScene& scene) : scene_(scene) {}
  json meshes = json::array();

  // Throws std::invalid_argument naming `what` for a size that is not positive or a mesh
  // whose triangles were not loaded.
  json add(const model::Visual& visual, const std::string& what) {
    const Geometry& g = visual.geometry;
    const Eigen::Vector4d rgba = visual.material ? visual.material->rgba : kDefaultRgba;
    json v = {{"origin", pose_array(visual.origin)},
              {"rgba", {rgba[0], rgba[1], rgba[2], rgba[3]}},
              {"emissive", visual.material && visual.material->emissive}};
    switch (g.kind) {
      case Geometry::Kind::kBox:
        if (!(g.box_size.array() > 0).all()) throw std::invalid_argument("viewer: " + what + ": box size must be positive");
        v["shape"] = "box";
        v["size"] = {g.box_size.x(), g.box_size.y(), g.box_size.z()};
        break;
      case Geometry::Kind::kCylinder:
        if (!(g.radius > 0 && g.length > 0)) throw std::invalid_argument("viewer: " + what + ": cylinder radius and length must be positive");
        v["shape"] = "cylinder";
        v["radius"] = g.radius;
        v["length"] = g.length;
        break;
      case Geometry::Kind::kSphere:
        if (!(g.radius > 0)) throw std::invalid_argument("viewer: " + what + ": sphere radius must be positive");
        v["shape"] = "sphere";
        v["radius"] = g.radius;
        break;
      case Geometry::Kind::kMesh: {
        if (!g.mesh) {
          throw std::invalid_argument("viewer: " + what + ": mesh '" + g.mesh_file.string() +
                                      "' was not loaded (load the model with its meshes)");
        }
        v["shape"] = "mesh";
        v["mesh"] = mesh_id(*g.mesh, g.mesh_file);
        v["scale"] = {g.mesh_scale.x(), g.mesh_scale.y(), g.mesh_scale.z()};
        break;
      }
    }
    return v;
  }

 private:
  std::size_t mesh_id(const model::TriangleMesh& tm, const std::filesystem::path& file) {
    auto [it, added] = ids_.emplace(&tm, scene_.meshes.size());
    if (added) {
      const bool colours = tm.has_file_colors && tm.colors.size() == tm.positions.size();
      const bool uvs = !tm.textured.empty() && tm.uvs.size() == tm.positions.size();
      scene_.meshes.push_back(mesh_bytes(tm, colours, uvs));
      // Each textured range of triangles with its image, every image file once.
      json textures = json::array();
      if (uvs) {
        for (const model::TexturedRange& range : tm.textured) {
          auto [image, fresh] = images_.emplace(range.image, scene_.textures.size());
          if (fresh) scene_.textures.push_back(texture_file(range.image));
          textures.push_back({{"url", "/api/texture/" + std::to_string(image->second)},
                              {"first", range.first_index},
                              {"count", range.index_count}});
        }
      }
      meshes.push_back({{"url", "/api/mesh/" + std::to_string(it->second)},
                        {"vertices", tm.positions.size()},
                        {"triangles", tm.indices.size() / 3},
                        {"normals", tm.normals.size() == tm.positions.size()},
                        {"colors", colours},
                        {"uvs", uvs},
                        {"textures", std::move(textures)},
                        {"file", file.filename().string()}});
    }
    return it->second;
  }

  ViewerScene& scene_;
  std::map<const model::TriangleMesh*, std::size_t> ids_;
  std::map<std::filesystem::path, std::size_t> images_;
};

json joint_json(const rig::JointSpec& joint) {
  return {{"name", joint.name},
          {"kind", joint.kind == rig::JointKind::kPrismatic ? "prismatic" : "revolute"},
          {"lower", joint.lower},
          {"upper", joint.upper}};
}

}  // namespace

const char* viewer_mode_name(ViewerMode mode) {
  switch (mode) {
    case ViewerMode::kLive: return "live";
    case ViewerMode::kPlayback: return "playback";
    case ViewerMode::kWatch: return "watch";
  }
  return "live";
}

std::vector<double> pose_array(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d& t = pose.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

ViewerScene describe_scene(const SceneDescription& d) {
  ViewerScene scene;
  json groups = json::array();
  for (const auto& [name, spec] : d.groups) {
    json joints = json::array();
    for (const auto& joint : spec.joints) joints.push_back(joint_json(joint));
    groups.push_back({{"name", name}, {"joints", joints}});
  }
  json cameras = json::array();
  for (const auto& c : d.cameras) {
    scene.cameras.push_back(c.name);
    cameras.push_back({{"name", c.name}, {"label", c.label}, {"width", c.width}, {"height", c.height},
                       {"cx", c.cx}, {"cy", c.cy}, {"stereo_eye", c.stereo_eye},
                       {"stream", "/stream/" + c.name + ".mjpg"}});
  }
  Visuals visuals_of(scene);
  json links = json::array();
  if (d.model) {
    for (const model::Link& link : d.model->links) {
      json visuals = json::array();
      for (std::size_t vi = 0; vi < link.visuals.size(); ++vi) {
        visuals.push_back(visuals_of.add(link.visuals[vi], "link '" + link.name + "' visual " + std::to_string(vi)));
      }
      links.push_back({{"name", link.name}, {"visuals", std::move(visuals)}});
    }
  }
  json objects = json::array();
  for (const ViewerObject& object : d.objects) {
    json visuals = json::array();
    for (std::size_t vi = 0; vi < object.visuals.size(); ++vi) {
      visuals.push_back(visuals_of.add(object.visuals[vi], "object '" + object.name + "'" +
                                                                 (object.visuals.size() > 1 ? " visual " + std::to_string(vi) : "")));
    }
    objects.push_back({{"name", object.name}, {"pose", pose_array(object.pose)}, {"visuals", std::move(visuals)}});
  }
  json j = {{"rig", d.rig_name},
            {"mode", viewer_mode_name(d.mode)},
            {"tick_seconds", d.tick_seconds},
            {"last_tick", d.last_tick},
            {"groups", groups},
            {"cameras", cameras},
            {"links", links},
            {"meshes", visuals_of.meshes},
            {"objects", objects},
            {"view", {{"eye", {d.view.eye.x(), d.view.eye.y(), d.view.eye.z()}},
                      {"target", {d.view.target.x(), d.view.target.y(), d.view.target.z()}},
                      {"fov_deg", d.view.fov_deg}}}};
  scene.json = j.dump();
  return scene;
}

ViewerView framing_view(const model::RobotModel& model, const std::vector<Eigen::Isometry3d>& world_T_links) {
  if (world_T_links.size() != model.links.size()) {
    throw std::invalid_argument("viewer: " + std::to_string(world_T_links.size()) + " link poses for a model of " +
                                std::to_string(model.links.size()) + " links");
  }
  Eigen::AlignedBox3d box;
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    for (const model::Visual& visual : model.links[l].visuals) {
      const Eigen::Isometry3d world_T_visual = world_T_links[l] * visual.origin;
      const Geometry& g = visual.geometry;
      if (g.kind == Geometry::Kind::kMesh && g.mesh) {
        for (const auto& p : g.mesh->positions) box.extend(world_T_visual * (p.cast<double>().cwiseProduct(g.mesh_scale)));
      } else {
        const double r = g.kind == Geometry::Kind::kBox ? 0.5 * g.box_size.norm() : std::max(g.radius, 0.5 * g.length);
        box.extend(world_T_visual.translation() - Eigen::Vector3d::Constant(r));
        box.extend(world_T_visual.translation() + Eigen::Vector3d::Constant(r));
      }
    }
  }
  ViewerView view;
  if (box.isEmpty()) return view;
  const Eigen::Vector3d centre = box.center();
  const double radius = std::max(0.5 * box.diagonal().norm(), 0.05);
  // Near enough that the robot fills the view: its bounding sphere is wider than what it holds.
  const double distance = 0.9 * radius / std::sin(0.5 * view.fov_deg * M_PI / 180.0);
  const Eigen::Vector3d from = Eigen::Vector3d(1.0, -1.2, 0.7).normalized();
  view.target = centre;
  view.eye = centre + distance * from;
  return view;
}

}  // namespace eyehand::serve
