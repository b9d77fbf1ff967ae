// What produced an image, for output manifests.
#pragma once

#include "sim/render/render_device.h"

#include <nlohmann/json.hpp>

namespace eyehand::render {

// {"gl_vendor", "gl_renderer", "gl_version", "egl_platform", "device_requested",
// "egl_device"} of the process's shared rendering context on `device` (created if
// needed; EYEHAND_RENDER_DEVICE overrides the device). Throws std::runtime_error when no
// headless context can be created.
nlohmann::json render_info(const RenderDevice& device = {});

// OpenGL objects alive in the process's shared rendering context (created if needed),
// counted by asking the context about every name up to `max_name`: names are small
// integers handed out in order, so a leak shows as a growing count (capped near
// max_name). For leak checks; leaves the shared context current on the calling thread.
struct GlObjectCounts {
  long buffers = 0, vertex_arrays = 0, framebuffers = 0, renderbuffers = 0, textures = 0, programs = 0, shaders = 0;
  long total() const { return buffers + vertex_arrays + framebuffers + renderbuffers + textures + programs + shaders; }
};
GlObjectCounts live_gl_objects(unsigned max_name = 16384);

}  // namespace eyehand::render
