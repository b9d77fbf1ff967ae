#include "sim/render/tessellate.h"

#include <algorithm>
#include <cmath>

namespace eyehand::render {

std::array<std::uint8_t, 4> to_rgba8(const Eigen::Vector4d& rgba) {
  std::array<std::uint8_t, 4> out{};
  for (int i = 0; i < 4; ++i) {
    out[i] = static_cast<std::uint8_t>(std::lround(std::clamp(rgba[i], 0.0, 1.0) * 255.0));
  }
  return out;
}

void CpuMesh::append(const CpuMesh& other) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  append_vertices(other);
  for (std::uint32_t i : other.indices) indices.push_back(base + i);
}

void CpuMesh::append_vertices(const CpuMesh& other) {
  const std::size_t base = positions.size();
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  colors.insert(colors.end(), other.colors.begin(), other.colors.end());
  if (!uvs.empty() || !other.uvs.empty()) {
    uvs.resize(base, Eigen::Vector2f::Zero());
    if (other.uvs.empty()) uvs.resize(positions.size(), Eigen::Vector2f::Zero());
    else uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  }
}

void CpuMesh::set_color(const Eigen::Vector4d& rgba) {
  colors.assign(positions.size(), to_rgba8(rgba));
}

namespace {

void add_vertex(CpuMesh& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  m.colors.push_back({255, 255, 255, 255});
}

}  // namespace

CpuMesh tessellate_box(const Eigen::Vector3d& size) {
  CpuMesh m;
  const Eigen::Vector3f h = (0.5 * size).cast<float>();
  // One quad per face, own normals so edges stay sharp.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[a] = c[0] * h[a];
        p[b] = c[1] * h[b];
        add_vertex(m, p, n);
      }
      // (a, b, axis) is right-handed, so corners 0..3 wind CCW seen from +axis.
      if (sign > 0) {
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      } else {
        m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
      }
    }
  }
  return m;
}

CpuMesh tessellate_cylinder(double radius, double length, int slices) {
  CpuMesh m;
  const float r = static_cast<float>(radius), hz = static_cast<float>(0.5 * length);
  // Side: a ring of vertex pairs with radial normals.
  for (int i = 0; i <= slices; ++i) {
    const double t = 2.0 * M_PI * (i % slices) / slices;  // the seam closes exactly
    const Eigen::Vector3f n(static_cast<float>(std::cos(t)), static_cast<float>(std::sin(t)), 0);
    add_vertex(m, Eigen::Vector3f(r * n.x(), r * n.y(), -hz), n);
    add_vertex(m, Eigen::Vector3f(r * n.x(), r * n.y(), hz), n);
  }
  for (int i = 0; i < slices; ++i) {
    const std::uint32_t b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * i + 2, t1 = 2 * i + 3;
    m.indices.insert(m.indices.end(), {b0, b1, t1, b0, t1, t0});
  }
  // Caps: a centre vertex and a ring with axial normals.
  for (int sign = -1; sign <= 1; sign += 2) {
    const Eigen::Vector3f n(0, 0, static_cast<float>(sign));
    const auto centre = static_cast<std::uint32_t>(m.positions.size());
    add_vertex(m, Eigen::Vector3f(0, 0, sign * hz), n);
    for (int i = 0; i <= slices; ++i) {
      const double t = 2.0 * M_PI * (i % slices) / slices;
      add_vertex(m, Eigen::Vector3f(r * static_cast<float>(std::cos(t)),
                                    r * static_cast<float>(std::sin(t)), sign * hz), n);
    }
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = centre + 1 + i, b = centre + 2 + i;
      if (sign > 0) {
        m.indices.insert(m.indices.end(), {centre, a, b});
      } else {
        m.indices.insert(m.indices.end(), {centre, b, a});
      }
    }
  }
  return m;
}

CpuMesh tessellate_sphere(double radius, int stacks, int slices) {
  CpuMesh m;
  for (int i = 0; i <= stacks; ++i) {
    const double phi = M_PI * i / stacks;  // from +z down to -z
    // Exact poles and seam, so that the surface closes without cracks.
    const double sin_phi = (i == 0 || i == stacks) ? 0.0 : std::sin(phi);
    const double cos_phi = i == 0 ? 1.0 : (i == stacks ? -1.0 : std::cos(phi));
    for (int j = 0; j <= slices; ++j) {
      const double theta = 2.0 * M_PI * (j % slices) / slices;
      const Eigen::Vector3d n(sin_phi * std::cos(theta), sin_phi * std::sin(theta), cos_phi);
      add_vertex(m, (radius * n).cast<float>(), n.cast<float>());
    }
  }
  const std::uint32_t row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = i * row + j, b = a + row, c = b + 1, d = a + 1;
      // a (upper) -> b (lower) -> c: counter-clockwise seen from outside.
      if (i != 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (i != stacks - 1) m.indices.insert(m.indices.end(), {d, b, c});
    }
  }
  return m;
}

CpuMesh tessellate_plane(double half_extent) {
  CpuMesh m;
  const float h = static_cast<float>(half_extent);
  const Eigen::Vector3f n(0, 0, 1);
  add_vertex(m, Eigen::Vector3f(-h, -h, 0), n);
  add_vertex(m, Eigen::Vector3f(h, -h, 0), n);
  add_vertex(m, Eigen::Vector3f(h, h, 0), n);
  add_vertex(m, Eigen::Vector3f(-h, h, 0), n);
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

}  // namespace eyehand::render
