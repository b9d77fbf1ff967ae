// A headless OpenGL context through EGL: no window system. The display comes from the
// chosen device (sim/render/render_device.h): a hardware device through
// EGL_EXT_platform_device when one is asked for or `auto` finds one, else Mesa's
// surfaceless platform; the context is made current without a surface, so all drawing
// goes into framebuffer objects.
#pragma once

#include "sim/render/render_device.h"

#include <memory>
#include <string>
#include <vector>

namespace eyehand::render {

enum class GlProfile {
  kCore33,         // OpenGL 3.3 core: what the renderer uses
  kCompatibility,  // legacy/compatibility profile: for fixed-function peers (MuJoCo's mjr_*)
};

// One device of eglQueryDevicesEXT's list (EGL_EXT_device_enumeration).
struct EglDeviceInfo {
  int index = 0;
  bool software = false;   // says EGL_MESA_device_software (Mesa's llvmpipe)
  std::string extensions;  // the device's own EGL extensions
  std::string drm_file;    // its DRM device or render node, when it names one
  std::string name;        // EGL_RENDERER_EXT (EGL_EXT_device_query_name), when offered
  // "0: software (EGL_MESA_device_software EGL_EXT_device_drm_render_node)"
  std::string description() const;
};

// Every EGL device, in EGL's order; empty when the EGL library enumerates none (no
// EGL_EXT_device_enumeration, or no device).
std::vector<EglDeviceInfo> egl_devices();
// One line per device ("  0: software (...)"), or "  (EGL enumerates no device)".
std::string egl_device_list(const std::vector<EglDeviceInfo>& devices);

class EglContext {
 public:
  // Creates the display of `device` (shared by every context on it in the process) and a
  // context of `profile`, and makes it current on the calling thread. The device is taken
  // as given: effective_render_device() is the caller's (shared() applies it). Throws
  // std::runtime_error naming every platform tried and its EGL error code when none
  // works, and listing the devices when `device` names one EGL does not have.
  explicit EglContext(GlProfile profile = GlProfile::kCore33, const RenderDevice& device = {});
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes this context current on the calling thread (no-op when it already is).
  // Throws std::runtime_error with the EGL error code on failure.
  void make_current() const;
  // Makes no context current on this thread when this one is, so that another thread
  // can take it (a context is current on one thread at a time).
  void release() const;
  bool is_current() const;

  // GL_VENDOR, GL_RENDERER, GL_VERSION.
  const std::string& gl_vendor() const { return gl_vendor_; }
  const std::string& gl_renderer() const { return gl_renderer_; }
  const std::string& gl_version() const { return gl_version_; }
  // Which EGL platform gave the display: "surfaceless (EGL_MESA_platform_surfaceless)"
  // or "device (EGL_EXT_platform_device)".
  const std::string& egl_platform() const;
  // The device asked for ("auto", "software", "1") and the one that renders: "surfaceless
  // Mesa" or a device's description().
  const RenderDevice& requested_device() const;
  const std::string& egl_device() const;

  // The process's OpenGL 3.3 core context on `device` (after EYEHAND_RENDER_DEVICE's
  // override), created on first use and shared by every Renderer on that device.
  // Contexts are used from one thread at a time. Throws as the constructor, and
  // std::invalid_argument for a bad EYEHAND_RENDER_DEVICE.
  static std::shared_ptr<EglContext> shared(const RenderDevice& device = {});

 private:
  struct Display;
  std::shared_ptr<Display> display_;
  void* context_ = nullptr;  // EGLContext
  std::string gl_vendor_, gl_renderer_, gl_version_;
};

}  // namespace eyehand::render
