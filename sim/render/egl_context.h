// A headless OpenGL context through EGL: no window system, no GPU. Tries Mesa's
// surfaceless platform first, then EGL_EXT_platform_device; the context is made
// current without a surface, so all drawing goes into framebuffer objects.
#pragma once

#include <memory>
#include <string>

namespace eyehand::render {

enum class GlProfile {
  kCore33,         // OpenGL 3.3 core: what the renderer uses
  kCompatibility,  // legacy/compatibility profile: for fixed-function peers (MuJoCo's mjr_*)
};

class EglContext {
 public:
  // Creates a display (shared by every context in the process) and a context of
  // `profile`, and makes it current on the calling thread. Throws std::runtime_error
  // naming every platform tried and its EGL error code when none works.
  explicit EglContext(GlProfile profile = GlProfile::kCore33);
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

  // GL_RENDERER, GL_VERSION, and which EGL platform gave the display
  // ("surfaceless (EGL_MESA_platform_surfaceless)" or "device (EGL_EXT_platform_device)").
  const std::string& gl_renderer() const { return gl_renderer_; }
  const std::string& gl_version() const { return gl_version_; }
  const std::string& egl_platform() const;

  // The process's OpenGL 3.3 core context, created on first use and shared by every
  // Renderer. Contexts are used from one thread at a time. Throws as the constructor.
  static std::shared_ptr<EglContext> shared();

 private:
  struct Display;
  std::shared_ptr<Display> display_;
  void* context_ = nullptr;  // EGLContext
  std::string gl_renderer_, gl_version_;
};

}  // namespace eyehand::render
