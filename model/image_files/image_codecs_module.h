// The table the image codecs module (image_codecs_module.cc) hands to image_files.cc. Both
// are built together; the version only guards against a stale module file left in a folder.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace eyehand {

struct ImageCodecsV1 {
  static constexpr int kVersion = 1;
  int version;
  bool (*encode)(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& out,
                 const std::vector<int>& params);
  cv::Mat (*read)(const std::string& file, int flags);
};

}  // namespace eyehand

// The module's one exported symbol.
extern "C" const eyehand::ImageCodecsV1* eyehand_image_codecs_v1();
