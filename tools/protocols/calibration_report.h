// Stereo calibration as `eyehand calibrate` does it, from image pairs to files: the
// OpenCV stereo file the opencv camera backend reads (stereo.yml), a report with the
// RMS and per-pair errors, the intrinsics and the baseline (report.md), and figures (a
// rectified pair with epipolar lines, rectified.png; the error per pair,
// per_pair_error.png). The command and the digital twin's self-calibration share it.
#pragma once

#include "vision/chessboard_calibration.h"

#include <filesystem>
#include <vector>

namespace eyehand::protocols {

// Calibrates from `pairs` with the lens model `model` and writes the four files into
// `dir` (which must exist). Throws what vision::calibrate_stereo throws, or
// std::runtime_error naming a file that cannot be written.
vision::StereoCalibrationResult calibrate_and_report(const std::vector<vision::ImagePair>& pairs,
                                                     const vision::ChessboardSpec& board, const std::filesystem::path& dir,
                                                     vision::LensModel model = vision::LensModel::kPlain);

}  // namespace eyehand::protocols
