#include "model/image_files/image_files.h"

#include "model/core/module_library.h"
#include "model/image_files/image_codecs_module.h"

#include <stdexcept>

namespace eyehand {
namespace {

#ifdef EYEHAND_LINKED_MODULES  // a build with the module's code linked in (the fuzz targets)
constexpr auto kLinkedEntry = &eyehand_image_codecs_v1;
#else
constexpr const ImageCodecsV1* (*kLinkedEntry)() = nullptr;
#endif

const ImageCodecsV1& codecs() {
  static const ImageCodecsV1& table = module_table<ImageCodecsV1>(
      "libeyehand_image_codecs.so", "eyehand_image_codecs_v1", reinterpret_cast<const void*>(&codecs), kLinkedEntry);
  return table;
}

}  // namespace

bool encode_image(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& out,
                  const std::vector<int>& params) {
  return codecs().encode(extension, image, out, params);
}

cv::Mat read_image(const std::filesystem::path& file, int flags) { return codecs().read(file.string(), flags); }

void write_png_atomic(const std::filesystem::path& file, const cv::Mat& image, Durability d) {
  std::vector<unsigned char> png;
  if (image.empty() || !encode_image(".png", image, png)) throw std::runtime_error("cannot encode '" + file.string() + "' as PNG");
  write_file_atomic(file, png.data(), png.size(), d);
}

}  // namespace eyehand
