#include "sim/render/render_device.h"

#include <cstdlib>
#include <stdexcept>

namespace eyehand::render {

RenderDevice RenderDevice::parse(const std::string& text) {
  if (text == "auto") return {};
  if (text == "software") return {Kind::kSoftware, -1};
  const bool digits = !text.empty() && text.size() <= 4 && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) {
    throw std::invalid_argument("render device '" + text +
                                "': expected auto, software or a device index (0, 1, ...; `eyehand info --renderer` lists them)");
  }
  return {Kind::kIndex, std::stoi(text)};
}

std::string RenderDevice::text() const {
  switch (kind) {
    case Kind::kAuto: return "auto";
    case Kind::kSoftware: return "software";
    case Kind::kIndex: return std::to_string(index);
  }
  return "?";
}

RenderDevice effective_render_device(const RenderDevice& configured) {
  const char* env = std::getenv(kRenderDeviceVariable);
  if (env == nullptr || *env == '\0') return configured;
  try {
    return RenderDevice::parse(env);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kRenderDeviceVariable) + ": " + e.what());
  }
}

}  // namespace eyehand::render
