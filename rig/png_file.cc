#include "rig/png_file.h"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>
#include <vector>

namespace eyehand::rig {

void write_png_atomic(const std::filesystem::path& file, const cv::Mat& image, Durability d) {
  std::vector<unsigned char> png;
  if (image.empty() || !cv::imencode(".png", image, png)) throw std::runtime_error("cannot encode '" + file.string() + "' as PNG");
  write_file_atomic(file, png.data(), png.size(), d);
}

}  // namespace eyehand::rig
