// Triangle meshes for URDF primitives and the ground, built on the CPU in the
// primitive's own frame (URDF conventions: box centred, cylinder along z centred,
// sphere centred). Triangles wind counter-clockwise seen from outside.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace eyehand::render {

struct CpuMesh {
  std::vector<Eigen::Vector3f> positions;  // m
  std::vector<Eigen::Vector3f> normals;    // unit
  std::vector<std::array<std::uint8_t, 4>> colors;  // RGBA8
  std::vector<Eigen::Vector2f> uvs;        // texture coordinates; empty: (0, 0) everywhere
  std::vector<std::uint32_t> indices;      // three per triangle

  // Appends `other` (indices shifted).
  void append(const CpuMesh& other);
  // Appends `other`'s vertices and their attributes only, not its triangles (the one
  // place a new vertex attribute is concatenated).
  void append_vertices(const CpuMesh& other);
  void set_color(const Eigen::Vector4d& rgba);  // every vertex, rgba in [0, 1]
};

std::array<std::uint8_t, 4> to_rgba8(const Eigen::Vector4d& rgba);

CpuMesh tessellate_box(const Eigen::Vector3d& size_m);
CpuMesh tessellate_cylinder(double radius_m, double length_m, int slices = 48);
// A UV sphere; vertices lie exactly on the sphere.
CpuMesh tessellate_sphere(double radius_m, int stacks = 24, int slices = 48);
// A square in the z = 0 plane, normal +z, centred at the origin.
CpuMesh tessellate_plane(double half_extent_m);

}  // namespace eyehand::render
