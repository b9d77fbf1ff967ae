// Triangle meshes read from files with assimp (OBJ, STL, COLLADA .dae, ...).
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <vector>

namespace eyehand::model {

// One mesh file flattened into a single triangle list, in the file's own units
// scaled to metres by the caller's URDF scale. Vertices, normals and colours are
// parallel arrays; colours are per-vertex RGBA in [0, 1], taken from the file's
// materials (diffuse colour) so that a multi-material mesh keeps its colours.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector4f> colors;
  std::vector<std::uint32_t> indices;  // three per triangle
  bool has_file_colors = false;        // true when the file carried material colours
};

// Reads a mesh file. Throws std::runtime_error naming the file when it does not
// exist, cannot be parsed, or holds no triangles.
std::shared_ptr<const TriangleMesh> load_mesh(const std::filesystem::path& file);

}  // namespace eyehand::model
