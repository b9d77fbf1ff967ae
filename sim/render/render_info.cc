#include "sim/render/render_info.h"

#include "sim/render/egl_context.h"
#include "sim/render/gl.h"

namespace eyehand::render {

nlohmann::json render_info(const RenderDevice& device) {
  const auto context = EglContext::shared(device);
  return nlohmann::json{{"gl_vendor", context->gl_vendor()},
                        {"gl_renderer", context->gl_renderer()},
                        {"gl_version", context->gl_version()},
                        {"egl_platform", context->egl_platform()},
                        {"device_requested", context->requested_device().text()},
                        {"egl_device", context->egl_device()}};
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
