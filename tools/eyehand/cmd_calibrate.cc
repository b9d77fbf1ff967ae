// eyehand calibrate --pairs DIR --board WxH --square M --out DIR: stereo calibration from
// chessboard image pairs (DIR/left/NAME and DIR/right/NAME, as `eyehand dump` writes
// them or a lab's capture tool saves them). Writes OUT/stereo.yml (the OpenCV stereo
// file the opencv camera backend reads), OUT/report.md (RMS and per-pair errors, the
// intrinsics and the baseline), OUT/rectified.png (a pair rectified, with epipolar
// lines) and OUT/per_pair_error.png.
#include "tools/eyehand/command.h"

#include "rig/output_folder.h"
#include "tools/protocols/calibration_report.h"
#include "vision/chessboard_calibration.h"

#include <opencv2/imgcodecs.hpp>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace eyehand::cli {
namespace {
namespace fs = std::filesystem;

// from_chars, not sscanf("%d"): a number past int's range is an error here, not undefined behaviour.
cv::Size parse_board(const std::string& text) {
  int w = 0, h = 0;
  const char* end = text.data() + text.size();
  const auto first = std::from_chars(text.data(), end, w);
  const bool separated = first.ec == std::errc{} && first.ptr != end && (*first.ptr == 'x' || *first.ptr == 'X');
  const auto second = separated ? std::from_chars(first.ptr + 1, end, h) : std::from_chars_result{end, std::errc::invalid_argument};
  if (!separated || second.ec != std::errc{} || second.ptr != end || w < 2 || h < 2 || w > 100 || h > 100) {
    throw std::invalid_argument("--board '" + text + "': expected the inner corners as WxH, e.g. 9x6 (2 to 100 each)");
  }
  return {w, h};
}

std::vector<vision::ImagePair> read_pairs(const fs::path& dir) {
  const fs::path left_dir = dir / "left", right_dir = dir / "right";
  std::error_code ec;
  if (!fs::is_directory(left_dir, ec) || !fs::is_directory(right_dir, ec)) {
    throw std::runtime_error("--pairs '" + dir.string() + "': expected the folders left/ and right/ with one image per pair");
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(left_dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff")) {
      names.push_back(e.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) throw std::runtime_error(left_dir.string() + ": no images");
  std::vector<vision::ImagePair> pairs;
  for (const std::string& n : names) {
    vision::ImagePair p;
    p.name = n;
    p.left = cv::imread((left_dir / n).string(), cv::IMREAD_COLOR);
    if (p.left.empty()) throw std::runtime_error((left_dir / n).string() + ": not an image OpenCV can read");
    if (!fs::exists(right_dir / n)) throw std::runtime_error((right_dir / n).string() + ": missing (the left image has no pair)");
    p.right = cv::imread((right_dir / n).string(), cv::IMREAD_COLOR);
    if (p.right.empty()) throw std::runtime_error((right_dir / n).string() + ": not an image OpenCV can read");
    pairs.push_back(std::move(p));
  }
  return pairs;
}

int run_calibrate(const std::string& pairs_dir, const std::string& board_text, double square_m, const std::string& out,
                  bool force) {
  vision::ChessboardSpec board;
  board.inner_corners = parse_board(board_text);
  board.square_m = square_m;
  board.validate();
  const std::vector<vision::ImagePair> pairs = read_pairs(pairs_dir);
  rig::prepare_output_folder(out, force);
  if (isatty(2)) std::fprintf(stderr, "calibrating from %zu pairs...\n", pairs.size());
  const fs::path dir(out);
  const vision::StereoCalibrationResult r = protocols::calibrate_and_report(pairs, board, dir);
  std::printf("RMS %.4f px over %zu pairs; baseline %.5f m; wrote %s\n", r.rms_px, r.used.size(), r.baseline_m(),
              (dir / "stereo.yml").c_str());
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND("calibrate",
                         "stereo calibration from chessboard image pairs (PAIRS/left/NAME, PAIRS/right/NAME): writes "
                         "the OpenCV stereo file the opencv camera backend reads, a report and figures",
                         [](CLI::App& app) -> std::function<int()> {
                           auto pairs = std::make_shared<std::string>();
                           auto board = std::make_shared<std::string>("9x6");
                           auto square = std::make_shared<double>(0.025);
                           auto out = std::make_shared<std::string>();
                           auto force = std::make_shared<bool>(false);
                           app.add_option("--pairs", *pairs, "folder with left/ and right/ images of the board")->required();
                           app.add_option("--board", *board, "inner corners of the chessboard, WxH")->capture_default_str();
                           app.add_option("--square", *square, "side of one square, m")->capture_default_str()->check(CLI::PositiveNumber);
                           app.add_option("--out", *out, "output folder")->required();
                           add_force_flag(app, *force);
                           return [=] { return run_calibrate(*pairs, *board, *square, *out, *force); };
                         });

}  // namespace eyehand::cli
