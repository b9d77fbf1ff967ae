// Images as bytes and files, through OpenCV's image codecs (imgcodecs). The codecs are an
// eyehand module (model/core/module_library.h says why), loaded the first time an image is
// encoded or read: a process that never touches an image file never loads GDAL, GDCM and
// the hundred other libraries imgcodecs is linked against. Nothing of eyehand links
// imgcodecs itself; a call to cv::imread or cv::imencode outside this folder fails to link.
#pragma once

#include "model/core/atomic_file.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>  // the IMREAD_ and IMWRITE_ flags only: enums, nothing to link

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand {

// cv::imencode's contract: `image` in the format of `extension` (".png", ".jpg", ".bmp")
// into `out`; false when it cannot be encoded so. Throws std::runtime_error naming the
// module when it cannot be loaded (and cv::Exception as imencode does).
bool encode_image(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& out,
                  const std::vector<int>& params = {});

// cv::imread's contract: the image in `file`, empty when the file is missing or is no image
// it can decode. Throws std::runtime_error naming the module when it cannot be loaded.
cv::Mat read_image(const std::filesystem::path& file, int flags = cv::IMREAD_COLOR);

// `image` encoded as PNG (lossless) and published as `file` through write_file_atomic.
// Throws std::runtime_error naming the file when the image is empty or cannot be encoded,
// or the write fails.
void write_png_atomic(const std::filesystem::path& file, const cv::Mat& image, Durability d = Durability::kNow);

}  // namespace eyehand
