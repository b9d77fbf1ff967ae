// Triangle meshes read from files with assimp (OBJ, STL, COLLADA .dae, ...).
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <vector>

namespace eyehand::model {

// Triangles of a mesh drawn with an image: a material whose diffuse colour is a texture.
struct TexturedRange {
  std::filesystem::path image;       // resolved against the mesh file's folder; exists
  std::uint32_t first_index = 0;     // into TriangleMesh::indices
  std::uint32_t index_count = 0;
};

// One mesh file flattened into a single triangle list, in the file's own units
// scaled to metres by the caller's URDF scale. Vertices, normals, colours and texture
// coordinates are parallel arrays; colours are per-vertex RGBA in [0, 1], taken from
// the file's materials (diffuse colour) so that a multi-material mesh keeps its colours.
// Textured triangles have white vertices (the image is their diffuse colour) and
// texture coordinates as OpenGL takes them (v = 0 at the image's bottom row).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector4f> colors;
  std::vector<Eigen::Vector2f> uvs;    // (0, 0) for vertices of untextured triangles
  std::vector<std::uint32_t> indices;  // three per triangle
  std::vector<TexturedRange> textured; // in index order, disjoint
  bool has_file_colors = false;        // true when the file carried material colours
};

// Reads a mesh file. Throws std::runtime_error naming the file when it does not
// exist, cannot be parsed, or holds no triangles, and naming the image as well when
// a texture it refers to does not exist or is embedded in the file (not supported).
std::shared_ptr<const TriangleMesh> load_mesh(const std::filesystem::path& file);

}  // namespace eyehand::model
