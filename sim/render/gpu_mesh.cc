#include "sim/render/gpu_mesh.h"

#include <cstddef>
#include <cstring>

namespace eyehand::render {
namespace {

struct Vertex {
  float position[3];
  float normal[3];
  std::uint8_t color[4];
  float uv[2];
};
static_assert(sizeof(Vertex) == 36);

}  // namespace

MeshRange GpuMeshBuilder::add(const CpuMesh& mesh) {
  MeshRange range;
  range.first_index = static_cast<std::uint32_t>(combined_.indices.size());
  range.index_count = static_cast<std::uint32_t>(mesh.indices.size());
  range.base_vertex = static_cast<std::int32_t>(combined_.positions.size());
  combined_.append_vertices(mesh);
  combined_.indices.insert(combined_.indices.end(), mesh.indices.begin(), mesh.indices.end());
  return range;
}

GpuMesh::GpuMesh(const GpuMeshBuilder& builder)
    : vao_(make_vertex_array()), vertices_(make_buffer()), indices_(make_buffer()) {
  const CpuMesh& m = builder.combined();
  std::vector<Vertex> interleaved(m.positions.size());
  for (std::size_t i = 0; i < interleaved.size(); ++i) {
    std::memcpy(interleaved[i].position, m.positions[i].data(), sizeof(float) * 3);
    std::memcpy(interleaved[i].normal, m.normals[i].data(), sizeof(float) * 3);
    std::memcpy(interleaved[i].color, m.colors[i].data(), 4);
    if (!m.uvs.empty()) std::memcpy(interleaved[i].uv, m.uvs[i].data(), sizeof(float) * 2);  // else (0, 0)
  }
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(Vertex)),
               interleaved.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, color)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, uv)));
  glBindVertexArray(0);
  check_gl("uploading scene meshes");
}

void GpuMesh::draw(const MeshRange& range) {
  glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(range.index_count), GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(static_cast<std::uintptr_t>(range.first_index) *
                                                         sizeof(std::uint32_t)),
                           range.base_vertex);
}

}  // namespace eyehand::render
