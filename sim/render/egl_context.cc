#include "sim/render/egl_context.h"

#include "sim/render/gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <map>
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

struct Device {
  EGLDeviceEXT handle = nullptr;
  EglDeviceInfo info;
};

// eglQueryDevicesEXT's list with what each device says of itself.
std::vector<Device> enumerate_devices() {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!has_extension(client_ext, "EGL_EXT_device_enumeration") || query_devices == nullptr) return {};
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count <= 0) return {};
  std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
  if (!query_devices(count, handles.data(), &count)) return {};
  std::vector<Device> out;
  for (EGLint i = 0; i < count; ++i) {
    Device d;
    d.handle = handles[static_cast<std::size_t>(i)];
    d.info.index = i;
    auto text = [&](EGLint name) -> std::string {
      if (query_string == nullptr) return {};
      const char* s = query_string(d.handle, name);
      if (s == nullptr) eglGetError();  // a string this device does not offer: not an error to keep
      return s ? s : "";
    };
    d.info.extensions = text(EGL_EXTENSIONS);
    d.info.software = has_extension(d.info.extensions.c_str(), "EGL_MESA_device_software");
    if (has_extension(d.info.extensions.c_str(), "EGL_EXT_device_drm")) d.info.drm_file = text(EGL_DRM_DEVICE_FILE_EXT);
    if (d.info.drm_file.empty() && has_extension(d.info.extensions.c_str(), "EGL_EXT_device_drm_render_node"))
      d.info.drm_file = text(EGL_DRM_RENDER_NODE_FILE_EXT);
    if (has_extension(d.info.extensions.c_str(), "EGL_EXT_device_query_name")) d.info.name = text(EGL_RENDERER_EXT);
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<EglDeviceInfo> infos(const std::vector<Device>& devices) {
  std::vector<EglDeviceInfo> out;
  for (const auto& d : devices) out.push_back(d.info);
  return out;
}

}  // namespace

std::string EglDeviceInfo::description() const {
  std::string s = std::to_string(index) + ": " + (software ? "software" : "hardware");
  if (!name.empty()) s += " " + name;
  if (!drm_file.empty()) s += " " + drm_file;
  return s + " (" + (extensions.empty() ? "no device extensions" : extensions) + ")";
}

std::vector<EglDeviceInfo> egl_devices() { return infos(enumerate_devices()); }

std::string egl_device_list(const std::vector<EglDeviceInfo>& devices) {
  if (devices.empty()) return "  (EGL enumerates no device)\n";
  std::string s;
  for (const auto& d : devices) s += "  " + d.description() + "\n";
  return s;
}

// One initialised EGLDisplay per device choice and process: eglTerminate is not reference
// counted, so every context on it shares this and the display is terminated when the
// last one goes.
struct EglContext::Display {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;
  std::string device;  // "surfaceless Mesa" or the device's description
  RenderDevice requested;

  explicit Display(const RenderDevice& wanted) : requested(wanted) {
    std::vector<std::string> tried;
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    const std::vector<Device> devices = enumerate_devices();
    const std::string listed = "EGL's devices:\n" + egl_device_list(infos(devices));
    if (get_platform_display == nullptr) {
      tried.push_back("eglGetPlatformDisplayEXT: not available (" + last_egl_error() + ")");
      fail(tried, listed);
    }
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const bool device_platform = has_extension(client_ext, "EGL_EXT_platform_device");
    auto try_device = [&](const Device& d) {
      const std::string label = "device " + std::to_string(d.info.index);
      if (!device_platform) {
        tried.push_back(label + ": EGL_EXT_platform_device not offered");
        return false;
      }
      if (!try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, d.handle, nullptr), label, &tried)) return false;
      platform = "device (EGL_EXT_platform_device)";
      device = d.info.description();
      return true;
    };
    auto try_surfaceless = [&] {
      if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
        tried.push_back("surfaceless: EGL_MESA_platform_surfaceless not offered");
        return false;
      }
      if (!try_display(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), "surfaceless",
                       &tried))
        return false;
      platform = "surfaceless (EGL_MESA_platform_surfaceless)";
      device = "surfaceless Mesa";
      return true;
    };

    switch (wanted.kind) {
      case RenderDevice::Kind::kIndex:
        if (wanted.index < 0 || wanted.index >= static_cast<int>(devices.size())) {
          throw std::runtime_error("render device " + wanted.text() + ": no such EGL device; " + listed);
        }
        if (try_device(devices[static_cast<std::size_t>(wanted.index)])) return;
        break;
      case RenderDevice::Kind::kSoftware: {
        bool found = false;
        for (const Device& d : devices) {
          if (!d.info.software) continue;
          found = true;
          if (try_device(d)) return;
        }
        if (!found) throw std::runtime_error("render device software: no EGL device says EGL_MESA_device_software; " + listed);
        break;
      }
      case RenderDevice::Kind::kAuto:
        // A hardware device first; else Mesa's surfaceless platform (llvmpipe on a machine
        // without a GPU), and any device at all as the last resort.
        for (const Device& d : devices)
          if (!d.info.software && try_device(d)) return;
        if (try_surfaceless()) return;
        for (const Device& d : devices)
          if (d.info.software && try_device(d)) return;
        if (devices.empty()) tried.push_back("device: EGL enumerates no device (EGL_EXT_device_enumeration)");
        break;
    }
    fail(tried, listed);
  }

  [[noreturn]] void fail(const std::vector<std::string>& tried, const std::string& listed) const {
    std::string message = "no headless EGL display could be opened for render device " + requested.text() + "; tried:";
    for (const auto& t : tried) message += "\n  " + t;
    throw std::runtime_error(message + "\n" + listed);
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

  static std::shared_ptr<Display> get(const RenderDevice& wanted) {
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<Display>> instances;
    std::lock_guard lock(mutex);
    auto& slot = instances[wanted.text()];
    auto d = slot.lock();
    if (!d) {
      d = std::make_shared<Display>(wanted);
      slot = d;
    }
    return d;
  }
};

EglContext::EglContext(GlProfile profile, const RenderDevice& device) : display_(Display::get(device)) {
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
  const auto* vendor = reinterpret_cast<const char*>(glGetString(GL_VENDOR));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (vendor == nullptr || renderer == nullptr || version == nullptr) {
    throw std::runtime_error("OpenGL context made current but glGetString returned nothing");
  }
  gl_vendor_ = vendor;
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
const RenderDevice& EglContext::requested_device() const { return display_->requested; }
const std::string& EglContext::egl_device() const { return display_->device; }

std::shared_ptr<EglContext> EglContext::shared(const RenderDevice& configured) {
  const RenderDevice device = effective_render_device(configured);
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<EglContext>> instances;
  std::lock_guard lock(mutex);
  auto& instance = instances[device.text()];
  if (!instance) instance = std::make_shared<EglContext>(GlProfile::kCore33, device);
  return instance;
}

}  // namespace eyehand::render
