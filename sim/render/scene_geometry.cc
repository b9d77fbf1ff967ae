#include "sim/render/scene_geometry.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace eyehand::render {
namespace {

[[noreturn]] void reject_visual(const model::Link& link, std::size_t visual, const std::string& what) {
  throw std::invalid_argument("link '" + link.name + "' visual " + std::to_string(visual) + ": " +
                              what);
}

CpuMesh from_triangle_mesh(const model::TriangleMesh& tm, const Eigen::Vector4d& material_rgba) {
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
  if (!tm.textured.empty()) m.uvs = tm.uvs;
  if (tm.has_file_colors && tm.colors.size() == tm.positions.size()) {
    m.colors.reserve(tm.colors.size());
    for (const auto& c : tm.colors) m.colors.push_back(to_rgba8(c.cast<double>()));
  } else {
    m.set_color(material_rgba);
  }
  return m;
}

}  // namespace

bool is_closed_outward(const CpuMesh& mesh) {
  // Weld vertices by exact position: files split vertices along sharp edges.
  std::map<std::tuple<float, float, float>, std::uint32_t> weld;
  std::vector<std::uint32_t> id(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    id[i] = weld.emplace(std::make_tuple(p.x(), p.y(), p.z()), static_cast<std::uint32_t>(weld.size()))
                .first->second;
  }
  // Closed and consistently wound: every directed edge once, and its reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  double volume6 = 0.0;  // six times the signed volume
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t v[3] = {id[mesh.indices[t]], id[mesh.indices[t + 1]], id[mesh.indices[t + 2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;  // degenerate
    for (int k = 0; k < 3; ++k) {
      if (++edges[{v[k], v[(k + 1) % 3]}] > 1) return false;
    }
    const Eigen::Vector3d a = mesh.positions[mesh.indices[t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[mesh.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[mesh.indices[t + 2]].cast<double>();
    volume6 += a.dot(b.cross(c));
  }
  for (const auto& [edge, count] : edges) {
    if (edges.find({edge.second, edge.first}) == edges.end()) return false;
  }
  return !edges.empty() && volume6 > 0.0;
}

namespace {

// Splits a mesh's item into its untextured and textured index ranges (one vertex range).
void add_mesh_items(const DrawItem& whole, const model::TriangleMesh& tm, std::vector<std::filesystem::path>& images,
                    std::vector<DrawItem>& items) {
  std::uint32_t next = 0;  // first index not yet in an item
  auto add = [&](std::uint32_t first, std::uint32_t count, int texture) {
    if (count == 0) return;
    DrawItem part = whole;
    part.range.first_index = whole.range.first_index + first;
    part.range.index_count = count;
    part.texture = texture;
    items.push_back(part);
  };
  for (const model::TexturedRange& t : tm.textured) {
    add(next, t.first_index - next, -1);
    auto found = std::find(images.begin(), images.end(), t.image);
    if (found == images.end()) found = images.insert(images.end(), t.image);
    add(t.first_index, t.index_count, static_cast<int>(found - images.begin()));
    next = t.first_index + t.index_count;
  }
  add(next, whole.range.index_count - next, -1);
}

}  // namespace

std::vector<DrawItem> build_scene_geometry(const model::RobotModel& model, GpuMeshBuilder& builder,
                                           std::vector<std::filesystem::path>& images) {
  std::vector<DrawItem> items;
  for (std::size_t li = 0; li < model.links.size(); ++li) {
    const model::Link& link = model.links[li];
    for (std::size_t vi = 0; vi < link.visuals.size(); ++vi) {
      const model::Visual& visual = link.visuals[vi];
      const model::Geometry& g = visual.geometry;
      const Eigen::Vector4d rgba = visual.material ? visual.material->rgba : kDefaultVisualRgba;
      const bool emissive = visual.material && visual.material->emissive;
      DrawItem item;
      item.link = static_cast<int>(li);
      item.link_T_geometry = visual.origin;
      item.mode = emissive ? ShadeMode::kEmissive : ShadeMode::kLit;
      CpuMesh mesh;
      switch (g.kind) {
        case model::Geometry::Kind::kBox:
          if (!(g.box_size.array() > 0).all()) reject_visual(link, vi, "box size must be positive");
          mesh = tessellate_box(g.box_size);
          mesh.set_color(rgba);
          break;
        case model::Geometry::Kind::kCylinder:
          if (!(g.radius > 0 && g.length > 0)) reject_visual(link, vi, "cylinder radius and length must be positive");
          mesh = tessellate_cylinder(g.radius, g.length);
          mesh.set_color(rgba);
          break;
        case model::Geometry::Kind::kSphere:
          if (!(g.radius > 0)) reject_visual(link, vi, "sphere radius must be positive");
          mesh = tessellate_sphere(g.radius);
          mesh.set_color(rgba);
          break;
        case model::Geometry::Kind::kMesh:
          if (!g.mesh) {
            reject_visual(link, vi, "mesh '" + g.mesh_file.string() +
                                 "' was not loaded (load the model with load_meshes = true)");
          }
          mesh = from_triangle_mesh(*g.mesh, rgba);
          if (emissive) mesh.set_color(rgba);
          item.scale = g.mesh_scale;
          // Back faces are culled only where that cannot open holes; a mirroring scale
          // turns the winding around.
          item.closed = is_closed_outward(mesh) && g.mesh_scale.prod() > 0;
          break;
      }
      item.range = builder.add(mesh);
      if (g.kind == model::Geometry::Kind::kMesh && !emissive && !g.mesh->textured.empty()) {
        add_mesh_items(item, *g.mesh, images, items);
      } else {
        items.push_back(item);
      }
    }
  }
  return items;
}

}  // namespace eyehand::render
