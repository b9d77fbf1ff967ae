// Which EGL device renders: the rig's `render.device` (auto | software | N), which the
// environment variable EYEHAND_RENDER_DEVICE overrides for a whole process (a batch job
// on a GPU node, a benchmark).
#pragma once

#include <string>

namespace eyehand::render {

struct RenderDevice {
  enum class Kind {
    kAuto,      // a hardware device when EGL enumerates one, else Mesa's surfaceless platform
    kSoftware,  // the device that says EGL_MESA_device_software (llvmpipe)
    kIndex,     // device `index` of eglQueryDevicesEXT's list
  };
  Kind kind = Kind::kAuto;
  int index = -1;  // with kIndex: >= 0

  // "auto", "software" or a device index ("0", "1", ...). Throws std::invalid_argument
  // quoting the text and the accepted forms.
  static RenderDevice parse(const std::string& text);
  // The form parse() reads back: "auto", "software", "2".
  std::string text() const;
  bool operator==(const RenderDevice& o) const { return kind == o.kind && index == o.index; }
  bool operator!=(const RenderDevice& o) const { return !(*this == o); }
};

// The environment variable that overrides every configured device.
inline constexpr const char* kRenderDeviceVariable = "EYEHAND_RENDER_DEVICE";

// `configured`, or what EYEHAND_RENDER_DEVICE says when it is set and not empty. Throws
// std::invalid_argument naming the variable when its value does not parse.
RenderDevice effective_render_device(const RenderDevice& configured);

}  // namespace eyehand::render
