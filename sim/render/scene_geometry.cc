#include "sim/render/scene_geometry.h"

#include <stdexcept>
#include <string>

namespace eyehand::render {
namespace {

[[noreturn]] void reject(const sim::Link& link, std::size_t visual, const std::string& what) {
  throw std::invalid_argument("link '" + link.name + "' visual " + std::to_string(visual) + ": " +
                              what);
}

CpuMesh from_triangle_mesh(const sim::TriangleMesh& tm, const Eigen::Vector4d& material_rgba) {
  CpuMesh m;
  m.positions = tm.positions;
  m.normals = tm.normals;
  if (m.normals.size() != m.positions.size()) {
    // Flat normals are recomputed below when the file has none.
    m.normals.assign(m.positions.size(), Eigen::Vector3f::Zero());
    for (std::size_t t = 0; t + 2 < tm.indices.size(); t += 3) {
      const auto &a = tm.positions[tm.indices[t]], &b = tm.positions[tm.indices[t + 1]],
                 &c = tm.positions[tm.indices[t + 2]];
      const Eigen::Vector3f n = (b - a).cross(c - a);
      for (int k = 0; k < 3; ++k) m.normals[tm.indices[t + k]] += n;
    }
    for (auto& n : m.normals) n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ();
  }
  m.indices = tm.indices;
  if (tm.has_file_colors && tm.colors.size() == tm.positions.size()) {
    m.colors.reserve(tm.colors.size());
    for (const auto& c : tm.colors) m.colors.push_back(to_rgba8(c.cast<double>()));
  } else {
    m.set_color(material_rgba);
  }
  return m;
}

}  // namespace

std::vector<DrawItem> build_scene_geometry(const sim::RobotModel& model, GpuMeshBuilder& builder) {
  std::vector<DrawItem> items;
  for (std::size_t li = 0; li < model.links.size(); ++li) {
    const sim::Link& link = model.links[li];
    for (std::size_t vi = 0; vi < link.visuals.size(); ++vi) {
      const sim::Visual& visual = link.visuals[vi];
      const sim::Geometry& g = visual.geometry;
      const Eigen::Vector4d rgba = visual.material ? visual.material->rgba : kDefaultVisualRgba;
      const bool emissive = visual.material && visual.material->emissive;
      DrawItem item;
      item.link = static_cast<int>(li);
      item.link_T_geometry = visual.origin;
      item.mode = emissive ? ShadeMode::kEmissive : ShadeMode::kLit;
      CpuMesh mesh;
      switch (g.kind) {
        case sim::Geometry::Kind::kBox:
          if (!(g.box_size.array() > 0).all()) reject(link, vi, "box size must be positive");
          mesh = tessellate_box(g.box_size);
          mesh.set_color(rgba);
          break;
        case sim::Geometry::Kind::kCylinder:
          if (!(g.radius > 0 && g.length > 0)) reject(link, vi, "cylinder radius and length must be positive");
          mesh = tessellate_cylinder(g.radius, g.length);
          mesh.set_color(rgba);
          break;
        case sim::Geometry::Kind::kSphere:
          if (!(g.radius > 0)) reject(link, vi, "sphere radius must be positive");
          mesh = tessellate_sphere(g.radius);
          mesh.set_color(rgba);
          break;
        case sim::Geometry::Kind::kMesh:
          if (!g.mesh) {
            reject(link, vi, "mesh '" + g.mesh_file.string() +
                                 "' was not loaded (load the model with load_meshes = true)");
          }
          mesh = from_triangle_mesh(*g.mesh, rgba);
          if (emissive) mesh.set_color(rgba);
          item.scale = g.mesh_scale;
          item.closed = false;  // files' winding is not trusted
          break;
      }
      item.range = builder.add(mesh);
      items.push_back(item);
    }
  }
  return items;
}

}  // namespace eyehand::render
