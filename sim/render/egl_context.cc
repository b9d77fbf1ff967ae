#include "sim/render/egl_context.h"

#include "sim/render/gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace eyehand::render {
namespace {

std::string egl_error_name(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(code));
      return buf;
    }
  }
}

std::string last_egl_error() {
  const EGLint code = eglGetError();
  return egl_error_name(code);
}

bool has_extension(const char* list, const std::string& name) {
  if (list == nullptr) return false;
  std::istringstream in(list);
  for (std::string token; in >> token;) {
    if (token == name) return true;
  }
  return false;
}

}  // namespace

// One initialised EGLDisplay per process: eglTerminate is not reference counted, so
// every context shares this and the display is terminated when the last one goes.
struct EglContext::Display {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;

  Display() {
    std::vector<std::string> tried;
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) {
      tried.push_back("eglGetPlatformDisplayEXT: not available (" + last_egl_error() + ")");
    }

    if (get_platform_display != nullptr) {
      if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
        tried.push_back("surfaceless: EGL_MESA_platform_surfaceless not offered");
      } else if (try_display(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                                  EGL_DEFAULT_DISPLAY, nullptr),
                             "surfaceless", &tried)) {
        platform = "surfaceless (EGL_MESA_platform_surfaceless)";
        return;
      }
    }

    if (get_platform_display != nullptr) {
      auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(
          eglGetProcAddress("eglQueryDevicesEXT"));
      if (!has_extension(client_ext, "EGL_EXT_platform_device") || query_devices == nullptr) {
        tried.push_back("device: EGL_EXT_platform_device or eglQueryDevicesEXT not offered");
      } else {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (!query_devices(16, devices, &count) || count == 0) {
          tried.push_back("device: eglQueryDevicesEXT found no device (" + last_egl_error() + ")");
        }
        for (EGLint i = 0; i < count; ++i) {
          if (try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                          "device " + std::to_string(i), &tried)) {
            platform = "device (EGL_EXT_platform_device)";
            return;
          }
        }
      }
    }

    std::string message = "no headless EGL display could be opened; tried:";
    for (const auto& t : tried) message += "\n  " + t;
    throw std::runtime_error(message);
  }

  ~Display() {
    if (display != EGL_NO_DISPLAY) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglTerminate(display);
    }
  }

  bool try_display(EGLDisplay candidate, const std::string& label, std::vector<std::string>* tried) {
    if (candidate == EGL_NO_DISPLAY) {
      tried->push_back(label + ": eglGetPlatformDisplayEXT failed (" + last_egl_error() + ")");
      return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(candidate, &major, &minor)) {
      tried->push_back(label + ": eglInitialize failed (" + last_egl_error() + ")");
      return false;
    }
    const char* ext = eglQueryString(candidate, EGL_EXTENSIONS);
    if (!has_extension(ext, "EGL_KHR_surfaceless_context")) {
      tried->push_back(label + ": EGL_KHR_surfaceless_context not offered");
      eglTerminate(candidate);
      return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      tried->push_back(label + ": eglBindAPI(EGL_OPENGL_API) failed (" + last_egl_error() + ")");
      eglTerminate(candidate);
      return false;
    }
    display = candidate;
    return true;
  }

  static std::shared_ptr<Display> get() {
    static std::mutex mutex;
    static std::weak_ptr<Display> instance;
    std::lock_guard lock(mutex);
    auto d = instance.lock();
    if (!d) {
      d = std::make_shared<Display>();
      instance = d;
    }
    return d;
  }
};

EglContext::EglContext(GlProfile profile) : display_(Display::get()) {
  EGLDisplay dpy = display_->display;
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                   EGL_DEPTH_SIZE, 24, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &num_configs) || num_configs < 1) {
    throw std::runtime_error("EGL (" + display_->platform +
                             "): no config with OpenGL and 8-bit RGB (" + last_egl_error() + ")");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    throw std::runtime_error("eglBindAPI(EGL_OPENGL_API) failed (" + last_egl_error() + ")");
  }
  std::vector<EGLint> ctx_attribs;
  if (profile == GlProfile::kCore33) {
    ctx_attribs = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                   EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  } else {
    ctx_attribs = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                   EGL_NONE};
  }
  context_ = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attribs.data());
  if (context_ == EGL_NO_CONTEXT) {
    throw std::runtime_error(std::string("eglCreateContext (OpenGL ") +
                             (profile == GlProfile::kCore33 ? "3.3 core" : "compatibility") +
                             ", " + display_->platform + ") failed (" + last_egl_error() + ")");
  }
  make_current();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (renderer == nullptr || version == nullptr) {
    throw std::runtime_error("OpenGL context made current but glGetString returned nothing");
  }
  gl_renderer_ = renderer;
  gl_version_ = version;
}

EglContext::~EglContext() {
  EGLDisplay dpy = display_->display;
  if (eglGetCurrentContext() == context_) {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(dpy, context_);
}

bool EglContext::is_current() const { return eglGetCurrentContext() == context_; }

void EglContext::make_current() const {
  if (is_current()) return;
  if (!eglMakeCurrent(display_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw std::runtime_error("eglMakeCurrent without a surface failed (" + last_egl_error() + ")");
  }
}

void EglContext::release() const {
  if (is_current()) eglMakeCurrent(display_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

const std::string& EglContext::egl_platform() const { return display_->platform; }

std::shared_ptr<EglContext> EglContext::shared() {
  static std::mutex mutex;
  static std::shared_ptr<EglContext> instance;
  std::lock_guard lock(mutex);
  if (!instance) instance = std::make_shared<EglContext>(GlProfile::kCore33);
  return instance;
}

}  // namespace eyehand::render
