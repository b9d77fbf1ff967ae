#include "sim/render/render_info.h"

#include "sim/render/egl_context.h"

namespace eyehand::render {

nlohmann::json render_info() {
  const auto context = EglContext::shared();
  return nlohmann::json{{"gl_renderer", context->gl_renderer()},
                        {"gl_version", context->gl_version()},
                        {"egl_platform", context->egl_platform()}};
}

}  // namespace eyehand::render
