#include "tools/protocols/calibration_report.h"

#include "model/core/atomic_file.h"
#include "model/image_files/image_files.h"
#include "tools/protocols/plot.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace eyehand::protocols {
namespace {
namespace fs = std::filesystem;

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
  eyehand::AtomicFileStream md(out / "report.md");
  char line[256];
  md << "# Stereo calibration\n\n";
  std::snprintf(line, sizeof line, "Board: %dx%d inner corners, %.4g m squares. Images %dx%d px.\n\n",
                board.inner_corners.width, board.inner_corners.height, board.square_m, r.image_size.width,
                r.image_size.height);
  md << line;
  std::snprintf(line, sizeof line, "RMS reprojection error %.4f px over %zu pairs (%zu without the board in both eyes).\n\n",
                r.rms_px, r.used.size(), r.rejected.size());
  md << line;
  const char* coefficients = r.model == vision::LensModel::kFisheye    ? "k1 k2 k3 k4"
                            : r.model == vision::LensModel::kRational ? "k1 k2 p1 p2 k3 k4 k5 k6"
                                                                      : "k1 k2 p1 p2 k3";
  md << "Lens model: " << vision::lens_model_name(r.model) << " (" << vision::lens_model_file_name(r.model) << ").\n\n";
  md << "| | fx | fy | cx | cy | distortion (" << coefficients << ") |\n|---|---|---|---|---|---|\n";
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

}  // namespace

vision::StereoCalibrationResult calibrate_and_report(const std::vector<vision::ImagePair>& pairs,
                                                     const vision::ChessboardSpec& board, const fs::path& dir,
                                                     vision::LensModel model) {
  const vision::StereoCalibrationResult r = vision::calibrate_stereo(pairs, board, 6, model);
  vision::write_stereo_calibration(r, dir / "stereo.yml");
  const auto first = std::find_if(pairs.begin(), pairs.end(), [&](const vision::ImagePair& p) { return p.name == r.used.front(); });
  write_png_atomic(dir / "rectified.png", vision::rectified_pair_with_epipolar_lines(r, *first));
  Series bars{"RMS reprojection error", {}, r.per_view_px, "boxes", "#3070b0"};
  for (std::size_t i = 0; i < r.per_view_px.size(); ++i) bars.x.push_back(static_cast<double>(i));
  Panel panel{"error per pair (" + std::to_string(r.used.size()) + " pairs)", "pair", "px", {bars}};
  save_png(Figure{"stereo calibration", {panel}}, dir / "per_pair_error.png");
  write_report(r, board, dir);
  return r;
}

}  // namespace eyehand::protocols
