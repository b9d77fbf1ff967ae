// What produced an image, for output manifests.
#pragma once

#include <nlohmann/json.hpp>

namespace eyehand::render {

// {"gl_renderer": GL_RENDERER, "gl_version": GL_VERSION, "egl_platform": ...} of the
// process's shared rendering context (created if needed). Throws std::runtime_error
// when no headless context can be created.
nlohmann::json render_info();

}  // namespace eyehand::render
