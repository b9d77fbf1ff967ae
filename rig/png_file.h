// Images as files: PNG (lossless), published whole through model/core/atomic_file.h.
#pragma once

#include "model/core/atomic_file.h"

#include <opencv2/core.hpp>

#include <filesystem>

namespace eyehand::rig {

// `image` encoded as PNG and published as `file`. Throws std::runtime_error naming the file
// when the image is empty or cannot be encoded, or the write fails.
void write_png_atomic(const std::filesystem::path& file, const cv::Mat& image, Durability d = Durability::kNow);

}  // namespace eyehand::rig
