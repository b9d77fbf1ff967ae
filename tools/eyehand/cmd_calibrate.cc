// eyehand calibrate --pairs DIR --board WxH --square M --out DIR: stereo calibration from
// chessboard image pairs (DIR/left/NAME and DIR/right/NAME, as `eyehand dump` writes
// them or a lab's capture tool saves them). Writes OUT/stereo.yml (the OpenCV stereo
// file the opencv camera backend reads), OUT/report.md (RMS and per-pair errors, the
// intrinsics and the baseline), OUT/rectified.png (a pair rectified, with epipolar
// lines) and OUT/per_pair_error.png.
#include "tools/eyehand/command.h"

#include "rig/atomic_file.h"
#include "rig/output_folder.h"
#include "tools/protocols/plot.h"
#include "vision/chessboard_calibration.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace eyehand::cli {
namespace {
namespace fs = std::filesystem;

cv::Size parse_board(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 2 || h < 2 ||
      w > 100 || h > 100) {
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

std::string matrix_row(const cv::Mat& m, int r) {
  std::string s;
  char cell[32];
  for (int c = 0; c < m.cols; ++c) {
    std::snprintf(cell, sizeof cell, "%s%.6g", c ? " " : "", m.at<double>(r, c));
    s += cell;
  }
  return s;
}

void write_report(const vision::StereoCalibrationResult& r, const vision::ChessboardSpec& board, const fs::path& out) {
  rig::AtomicFileStream md(out / "report.md");
  char line[256];
  md << "# Stereo calibration\n\n";
  std::snprintf(line, sizeof line, "Board: %dx%d inner corners, %.4g m squares. Images %dx%d px.\n\n",
                board.inner_corners.width, board.inner_corners.height, board.square_m, r.image_size.width,
                r.image_size.height);
  md << line;
  std::snprintf(line, sizeof line, "RMS reprojection error %.4f px over %zu pairs (%zu without the board in both eyes).\n\n",
                r.rms_px, r.used.size(), r.rejected.size());
  md << line;
  md << "| | fx | fy | cx | cy | distortion (k1 k2 p1 p2 k3) |\n|---|---|---|---|---|---|\n";
  for (int e = 0; e < 2; ++e) {
    const cv::Mat& M = e ? r.M2 : r.M1;
    const cv::Mat& D = e ? r.D2 : r.D1;
    std::snprintf(line, sizeof line, "| %s | %.3f | %.3f | %.3f | %.3f | ", e ? "right" : "left", M.at<double>(0, 0),
                  M.at<double>(1, 1), M.at<double>(0, 2), M.at<double>(1, 2));
    md << line << matrix_row(D.reshape(1, 1), 0) << " |\n";
  }
  std::snprintf(line, sizeof line, "\nBaseline %.5f m; T = [%s] m.\n\n", r.baseline_m(), matrix_row(r.T.reshape(1, 1), 0).c_str());
  md << line;
  std::snprintf(line, sizeof line, "Rectified: fx %.3f, cx %.3f, cy %.3f (P1); P2[0][3] = %.4f (= -fx B).\n\n",
                r.P1.at<double>(0, 0), r.P1.at<double>(0, 2), r.P1.at<double>(1, 2), r.P2.at<double>(0, 3));
  md << line;
  md << "![error per pair](per_pair_error.png)\n\n![a rectified pair with epipolar lines](rectified.png)\n\n";
  md << "| pair | RMS error (px) |\n|---|---|\n";
  for (std::size_t i = 0; i < r.used.size() && i < r.per_view_px.size(); ++i) {
    std::snprintf(line, sizeof line, "| %s | %.4f |\n", r.used[i].c_str(), r.per_view_px[i]);
    md << line;
  }
  for (const auto& n : r.rejected) md << "| " << n << " | board not found in both eyes |\n";
  md.commit();
}

int run_calibrate(const std::string& pairs_dir, const std::string& board_text, double square_m, const std::string& out,
                  bool force) {
  vision::ChessboardSpec board;
  board.inner_corners = parse_board(board_text);
  board.square_m = square_m;
  board.validate();
  const std::vector<vision::ImagePair> pairs = read_pairs(pairs_dir);
  rig::prepare_output_folder(out, force);
  const bool progress = isatty(2);
  if (progress) std::fprintf(stderr, "calibrating from %zu pairs...\n", pairs.size());
  const vision::StereoCalibrationResult r = vision::calibrate_stereo(pairs, board);
  const fs::path dir(out);
  vision::write_stereo_calibration(r, dir / "stereo.yml");
  const auto first = std::find_if(pairs.begin(), pairs.end(), [&](const vision::ImagePair& p) { return p.name == r.used.front(); });
  if (!cv::imwrite((dir / "rectified.png").string(), vision::rectified_pair_with_epipolar_lines(r, *first))) {
    throw std::runtime_error((dir / "rectified.png").string() + ": cannot write");
  }
  protocols::Series bars{"RMS reprojection error", {}, r.per_view_px, "boxes", "#3070b0"};
  for (std::size_t i = 0; i < r.per_view_px.size(); ++i) bars.x.push_back(static_cast<double>(i));
  protocols::Panel panel{"error per pair (" + std::to_string(r.used.size()) + " pairs)", "pair", "px", {bars}};
  protocols::save_png(protocols::Figure{"stereo calibration", {panel}}, dir / "per_pair_error.png");
  write_report(r, board, dir);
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
