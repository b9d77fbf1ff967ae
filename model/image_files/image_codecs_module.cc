// The image codecs module: the one place of eyehand that calls OpenCV's imgcodecs.
#include "model/image_files/image_codecs_module.h"

#include <opencv2/imgcodecs.hpp>

namespace {

bool encode(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& out,
            const std::vector<int>& params) {
  return cv::imencode(extension, image, out, params);
}

cv::Mat read(const std::string& file, int flags) { return cv::imread(file, flags); }

}  // namespace

extern "C" __attribute__((visibility("default"))) const eyehand::ImageCodecsV1* eyehand_image_codecs_v1() {
  static const eyehand::ImageCodecsV1 table{eyehand::ImageCodecsV1::kVersion, &encode, &read};
  return &table;
}
