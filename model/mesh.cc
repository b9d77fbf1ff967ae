// Mesh files through assimp, flattened into one triangle list per file.
//
// Vertex coordinates are taken as the file writes them: a COLLADA file's up_axis is
// ignored (as URDF tools do), its <unit> scale is applied.
#include "model/mesh.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace eyehand::model {
namespace fs = std::filesystem;

namespace {

Eigen::Matrix4f to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4f out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m[r][c];
  return out;
}

// The diffuse texture of `mat`, resolved against the mesh file's folder; empty when the
// material has none.
fs::path diffuse_texture(const aiMaterial& mat, const fs::path& file) {
  aiString name;
  if (mat.GetTextureCount(aiTextureType_DIFFUSE) == 0 ||
      mat.GetTexture(aiTextureType_DIFFUSE, 0, &name) != AI_SUCCESS) {
    return {};
  }
  std::string path = name.C_Str();
  if (!path.empty() && path[0] == '*') {
    throw std::runtime_error(file.string() + ": texture '" + path +
                             "' is embedded in the mesh file; only image files beside it are supported");
  }
  if (path.rfind("file://", 0) == 0) path.erase(0, 7);
  fs::path image = fs::path(path).is_absolute() ? fs::path(path) : file.parent_path() / path;
  std::error_code ec;
  if (!fs::is_regular_file(image, ec)) {
    throw std::runtime_error(file.string() + ": texture image '" + path + "' does not exist (looked for " +
                             image.lexically_normal().string() + ")");
  }
  return image.lexically_normal();
}

struct Flattener {
  const aiScene& scene;
  const fs::path& file;
  TriangleMesh& out;

  void node(const aiNode& n, const Eigen::Matrix4f& parent) {
    const Eigen::Matrix4f world = parent * to_eigen(n.mTransformation);
    const Eigen::Matrix3f normal_matrix = world.topLeftCorner<3, 3>().inverse().transpose();
    for (unsigned k = 0; k < n.mNumMeshes; ++k) mesh(*scene.mMeshes[n.mMeshes[k]], world, normal_matrix);
    for (unsigned k = 0; k < n.mNumChildren; ++k) node(*n.mChildren[k], world);
  }

  void mesh(const aiMesh& m, const Eigen::Matrix4f& world, const Eigen::Matrix3f& normal_matrix) {
    if (!(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) return;
    Eigen::Vector4f diffuse(0.7f, 0.7f, 0.7f, 1.0f);
    bool colored = false;
    fs::path texture;
    if (m.mMaterialIndex < scene.mNumMaterials) {
      const aiMaterial& mat = *scene.mMaterials[m.mMaterialIndex];
      if (m.HasTextureCoords(0)) texture = diffuse_texture(mat, file);
      aiColor4D c;
      if (mat.GetName() != aiString(AI_DEFAULT_MATERIAL_NAME) &&
          mat.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
        diffuse = Eigen::Vector4f(c.r, c.g, c.b, c.a);
        float opacity = 1.0f;
        if (mat.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) diffuse[3] = c.a * opacity;
        colored = true;
      }
    }
    if (!texture.empty()) {  // the image is the diffuse colour; keep the opacity
      diffuse = Eigen::Vector4f(1.0f, 1.0f, 1.0f, diffuse[3]);
      colored = true;
    }
    const bool vertex_colors = m.HasVertexColors(0) && texture.empty();
    out.has_file_colors = out.has_file_colors || colored || vertex_colors;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D& p = m.mVertices[v];
      out.positions.push_back((world * Eigen::Vector4f(p.x, p.y, p.z, 1.0f)).head<3>());
      // Zero normals (some STL writers leave them so) are rebuilt from the faces below.
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      if (m.HasNormals()) {
        n = (normal_matrix * Eigen::Vector3f(m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z));
        if (n.norm() > 1e-12f) n.normalize(); else n.setZero();
      }
      out.normals.push_back(n);
      if (texture.empty()) {
        out.uvs.emplace_back(0.0f, 0.0f);
      } else {
        out.uvs.emplace_back(m.mTextureCoords[0][v].x, m.mTextureCoords[0][v].y);
      }
      if (vertex_colors) {
        const aiColor4D& c = m.mColors[0][v];
        out.colors.emplace_back(c.r, c.g, c.b, c.a);
      } else {
        out.colors.push_back(diffuse);
      }
    }
    // A mirroring node transform flips the winding; keep triangles front-facing.
    const bool mirrored = world.topLeftCorner<3, 3>().determinant() < 0;
    const auto first_index = static_cast<std::uint32_t>(out.indices.size());
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.indices.push_back(base + face.mIndices[0]);
      out.indices.push_back(base + face.mIndices[mirrored ? 2 : 1]);
      out.indices.push_back(base + face.mIndices[mirrored ? 1 : 2]);
    }
    const auto count = static_cast<std::uint32_t>(out.indices.size()) - first_index;
    if (!texture.empty() && count > 0) {
      TexturedRange* last = out.textured.empty() ? nullptr : &out.textured.back();
      if (last && last->image == texture && last->first_index + last->index_count == first_index) {
        last->index_count += count;
      } else {
        out.textured.push_back(TexturedRange{texture, first_index, count});
      }
    }
    repair_normals(base);
  }

  // Area-weighted face normals for the vertices (from `first` on) that have none.
  void repair_normals(std::uint32_t first) {
    std::vector<Eigen::Vector3f> sum(out.positions.size() - first, Eigen::Vector3f::Zero());
    bool any_missing = false;
    for (std::size_t v = first; v < out.normals.size(); ++v) any_missing |= out.normals[v].isZero();
    if (!any_missing) return;
    for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3) {
      const std::uint32_t a = out.indices[t], b = out.indices[t + 1], c = out.indices[t + 2];
      if (a < first) continue;
      const Eigen::Vector3f face = (out.positions[b] - out.positions[a]).cross(out.positions[c] - out.positions[a]);
      for (std::uint32_t v : {a, b, c}) sum[v - first] += face;
    }
    for (std::size_t v = first; v < out.normals.size(); ++v) {
      if (!out.normals[v].isZero()) continue;
      const Eigen::Vector3f n = sum[v - first];
      out.normals[v] = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ();
    }
  }
};

std::shared_ptr<const TriangleMesh> read_mesh(const fs::path& file) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                         aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw std::runtime_error(file.string() + ": cannot parse the mesh: " + importer.GetErrorString());
  }
  auto mesh = std::make_shared<TriangleMesh>();
  Flattener{*scene, file, *mesh}.node(*scene->mRootNode, Eigen::Matrix4f::Identity());
  if (mesh->indices.empty()) throw std::runtime_error(file.string() + ": the mesh holds no triangles");
  return mesh;
}

}  // namespace

std::shared_ptr<const TriangleMesh> load_mesh(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw std::runtime_error(file.string() + ": mesh file does not exist");
  const fs::path key = fs::canonical(file, ec);
  const auto stamp = fs::last_write_time(file, ec);

  // Cache within the process: a rig loads the same mesh for visual and collision, and
  // several models of one rig are built (kinematics, physics, renderer).
  struct Entry {
    fs::file_time_type stamp;
    std::shared_ptr<const TriangleMesh> mesh;
  };
  static std::mutex mutex;
  static std::map<fs::path, Entry> cache;
  {
    std::lock_guard lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end() && it->second.stamp == stamp) return it->second.mesh;
  }
  // Read through the canonical path, so that texture images resolve against the real
  // folder: a cached mesh outlives the symlink (a package root) it was found through.
  auto mesh = read_mesh(key.empty() ? file : key);
  std::lock_guard lock(mutex);
  cache[key] = Entry{stamp, mesh};
  return mesh;
}

}  // namespace eyehand::model
