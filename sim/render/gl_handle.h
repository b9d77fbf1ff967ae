// RAII ownership of one OpenGL object name. The context that created it must be
// current when the handle is destroyed (the Renderer makes sure of that).
#pragma once

#include "sim/render/gl.h"

#include <utility>

namespace eyehand::render {

template <void (*Delete)(GLuint)>
class GlHandle {
 public:
  GlHandle() = default;
  explicit GlHandle(GLuint id) : id_(id) {}
  ~GlHandle() { reset(); }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;
  GlHandle(GlHandle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlHandle& operator=(GlHandle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GLuint get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void renderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void program(GLuint id) { glDeleteProgram(id); }
inline void shader(GLuint id) { glDeleteShader(id); }
inline void texture(GLuint id) { glDeleteTextures(1, &id); }
}  // namespace gl_delete

using GlBuffer = GlHandle<gl_delete::buffer>;
using GlVertexArray = GlHandle<gl_delete::vertex_array>;
using GlFramebuffer = GlHandle<gl_delete::framebuffer>;
using GlRenderbuffer = GlHandle<gl_delete::renderbuffer>;
using GlProgram = GlHandle<gl_delete::program>;
using GlShader = GlHandle<gl_delete::shader>;
using GlTexture = GlHandle<gl_delete::texture>;

inline GlBuffer make_buffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return GlBuffer(id);
}
inline GlVertexArray make_vertex_array() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return GlVertexArray(id);
}
inline GlFramebuffer make_framebuffer() {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  return GlFramebuffer(id);
}
inline GlTexture make_texture() {
  GLuint id = 0;
  glGenTextures(1, &id);
  return GlTexture(id);
}
inline GlRenderbuffer make_renderbuffer() {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  return GlRenderbuffer(id);
}

// Throws std::runtime_error naming `what` and the GL error code if glGetError reports one.
void check_gl(const char* what);

}  // namespace eyehand::render
