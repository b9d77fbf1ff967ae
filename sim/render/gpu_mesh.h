// All of a scene's triangles in one vertex array (one VBO, one index buffer), so that
// drawing the scene binds buffers once and every object is a sub-range.
#pragma once

#include "sim/render/gl_handle.h"
#include "sim/render/tessellate.h"

#include <cstdint>

namespace eyehand::render {

struct MeshRange {
  std::uint32_t first_index = 0;  // into the shared index buffer
  std::uint32_t index_count = 0;
  std::int32_t base_vertex = 0;
};

// Collects meshes on the CPU, then uploads them once.
class GpuMeshBuilder {
 public:
  MeshRange add(const CpuMesh& mesh);
  const CpuMesh& combined() const { return combined_; }

 private:
  CpuMesh combined_;  // indices kept local to each mesh; base_vertex offsets them
};

class GpuMesh {
 public:
  // Uploads everything `builder` holds; requires a current GL context. Throws
  // std::runtime_error on a GL error.
  explicit GpuMesh(const GpuMeshBuilder& builder);
  void bind() const { glBindVertexArray(vao_.get()); }
  static void draw(const MeshRange& range);

 private:
  GlVertexArray vao_;
  GlBuffer vertices_, indices_;
};

}  // namespace eyehand::render
