// eyehand calibrate --pairs DIR --board WxH --square M [--model plain|rational|fisheye]
// --out DIR: stereo calibration from chessboard image pairs (DIR/left/NAME and
// DIR/right/NAME as `eyehand dump` writes them, or DIR/leftNN and DIR/rightNN as
// OpenCV's samples name them). Writes OUT/stereo.yml (the OpenCV stereo
// file the opencv camera backend reads), OUT/report.md (RMS and per-pair errors, the
// intrinsics and the baseline), OUT/rectified.png (a pair rectified, with epipolar
// lines) and OUT/per_pair_error.png.
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"

#include "model/image_files/image_files.h"
#include "rig/output_folder.h"
#include "tools/protocols/calibration_report.h"
#include "vision/chessboard_calibration.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <map>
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

bool is_image(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff";
}

bool starts_with_side(const std::string& name, const std::string& side) {
  if (name.size() < side.size()) return false;
  for (std::size_t i = 0; i < side.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(name[i])) != side[i]) return false;
  }
  return true;
}

// What pairs a left image with a right one: the file name without a leading "left" or
// "right" (any case, and one '_' or '-' after it). So left/000012.png goes with
// right/000012.png, left/left01.jpg with right/right01.jpg, and in one folder
// left01.jpg with right01.jpg, as OpenCV's own sample pairs are named.
std::string pair_key(const std::string& name, const std::string& side) {
  if (!starts_with_side(name, side)) return name;
  std::string rest = name.substr(side.size());
  if (!rest.empty() && (rest[0] == '_' || rest[0] == '-')) rest.erase(0, 1);
  return rest;
}

// One side's images by pair key; `only_side` keeps only names starting with the side.
std::map<std::string, fs::path> side_images(const fs::path& dir, const std::string& side, bool only_side) {
  std::map<std::string, fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !is_image(e.path()) || (only_side && !starts_with_side(name, side))) continue;
    const auto [at, added] = out.emplace(pair_key(name, side), e.path());
    if (!added) {
      throw std::runtime_error(e.path().string() + " and " + at->second.string() + ": two " + side +
                               " images of one pair; name them apart");
    }
  }
  return out;
}

// Pairs from DIR/left/ and DIR/right/, or from images named left* and right* in DIR.
std::vector<vision::ImagePair> read_pairs(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("--pairs '" + dir.string() + "': not a folder (expected one holding left/ and right/, " +
                             "or images named left01.png, right01.png ...)");
  const bool folders = fs::is_directory(dir / "left", ec) && fs::is_directory(dir / "right", ec);
  const auto left = side_images(folders ? dir / "left" : dir, "left", !folders);
  const auto right = side_images(folders ? dir / "right" : dir, "right", !folders);
  if (left.empty()) {
    throw std::runtime_error("--pairs '" + dir.string() + "': no left images; expected the folders left/ and right/ " +
                             "with one image per pair, or images named left01.png, right01.png ... in the folder");
  }
  std::vector<vision::ImagePair> pairs;
  for (const auto& [key, path] : left) {
    const auto other = right.find(key);
    if (other == right.end()) {
      throw std::runtime_error(path.string() + ": no right image pairs with it (expected " +
                               (folders ? (dir / "right").string() + "/" + key + " or right" + key
                                        : (dir / ("right" + key)).string()) + ")");
    }
    vision::ImagePair p;
    p.name = path.filename().string();
    p.left = eyehand::read_image(path, cv::IMREAD_COLOR);
    if (p.left.empty()) throw std::runtime_error(path.string() + ": not an image OpenCV can read");
    p.right = eyehand::read_image(other->second, cv::IMREAD_COLOR);
    if (p.right.empty()) throw std::runtime_error(other->second.string() + ": not an image OpenCV can read");
    pairs.push_back(std::move(p));
  }
  for (const auto& [key, path] : right) {
    if (!left.count(key)) throw std::runtime_error(path.string() + ": no left image pairs with it");
  }
  return pairs;
}

int run_calibrate(const std::string& pairs_dir, const std::string& board_text, double square_m, const std::string& model,
                  const std::string& out, bool force) {
  const vision::LensModel lens = vision::lens_model_from_name(model);
  vision::ChessboardSpec board;
  board.inner_corners = parse_board(board_text);
  board.square_m = square_m;
  board.validate();
  const std::vector<vision::ImagePair> pairs = read_pairs(pairs_dir);
  const rig::OutputFolder out_folder = rig::prepare_output_folder(out, force, "--out", {pairs_dir});
  if (isatty(2)) std::fprintf(stderr, "calibrating from %zu pairs...\n", pairs.size());
  const fs::path dir(out);
  const vision::StereoCalibrationResult r = protocols::calibrate_and_report(pairs, board, dir, lens);
  std::printf("RMS %.4f px over %zu pairs (%s lens model); baseline %.5f m; wrote %s\n", r.rms_px, r.used.size(),
              vision::lens_model_name(lens), r.baseline_m(), (dir / "stereo.yml").c_str());
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND("calibrate",
                         "stereo calibration from chessboard image pairs (PAIRS/left/NAME and PAIRS/right/NAME, or "
                         "PAIRS/leftNN and PAIRS/rightNN): writes "
                         "the OpenCV stereo file the opencv camera backend reads, a report and figures",
                         [](CLI::App& app) -> std::function<int()> {
                           auto pairs = std::make_shared<std::string>();
                           auto board = std::make_shared<std::string>("9x6");
                           auto square = std::make_shared<double>(0.025);
                           auto model = std::make_shared<std::string>("plain");
                           auto out = std::make_shared<std::string>();
                           auto force = std::make_shared<bool>(false);
                           app.add_option("--pairs", *pairs,
                                          "folder with left/ and right/ images of the board, or with images named "
                                          "leftNN and rightNN")
                               ->required();
                           app.add_option("--board", *board, "inner corners of the chessboard, WxH")->capture_default_str();
                           app.add_option("--square", *square, "side of one square, m")->capture_default_str()->check(eyehand::cli::positive_up_to(10, "m"));
                           app.add_option("--model", *model,
                                          "lens model: plain (k1 k2 p1 p2), rational (k1..k6 p1 p2) or fisheye "
                                          "(cv::fisheye, k1..k4)")
                               ->capture_default_str()
                               ->check(CLI::IsMember({"plain", "rational", "fisheye"}));
                           app.add_option("--out", *out, "output folder")->required();
                           add_force_flag(app, *force);
                           return [=] { return run_calibrate(*pairs, *board, *square, *model, *out, *force); };
                         });

}  // namespace eyehand::cli
