#include "sim/render/render_info.h"

#include "sim/render/egl_context.h"
#include "sim/render/gl.h"

namespace eyehand::render {

nlohmann::json render_info() {
  const auto context = EglContext::shared();
  return nlohmann::json{{"gl_renderer", context->gl_renderer()},
                        {"gl_version", context->gl_version()},
                        {"egl_platform", context->egl_platform()}};
}

GlObjectCounts live_gl_objects(unsigned max_name) {
  const auto context = EglContext::shared();
  context->make_current();
  GlObjectCounts n;
  for (GLuint id = 1; id <= max_name; ++id) {
    n.buffers += glIsBuffer(id) == GL_TRUE;
    n.vertex_arrays += glIsVertexArray(id) == GL_TRUE;
    n.framebuffers += glIsFramebuffer(id) == GL_TRUE;
    n.renderbuffers += glIsRenderbuffer(id) == GL_TRUE;
    n.textures += glIsTexture(id) == GL_TRUE;
    n.programs += glIsProgram(id) == GL_TRUE;
    n.shaders += glIsShader(id) == GL_TRUE;
  }
  return n;
}

}  // namespace eyehand::render
