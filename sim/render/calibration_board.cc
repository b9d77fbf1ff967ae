#include "sim/render/calibration_board.h"

#include "model/image_files/image_files.h"

#include <Eigen/Geometry>

#include <fstream>
#include <locale>
#include <random>
#include <sstream>
#include <stdexcept>

namespace eyehand::render {
namespace fs = std::filesystem;

namespace {

// A folder name goes into an XML attribute: '&' or a quote in it must stay text.
std::string xml_attribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// The classic locale: a mesh's coordinates are "0.5", whatever the host program chose.
void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

model::RobotModel calibration_board_model(const CalibrationBoard& b, const fs::path& dir) {
  fs::create_directories(dir);
  const int t = b.texels_per_square, nx = b.squares_x + 2, ny = b.squares_y + 2;
  cv::Mat texture(ny * t, nx * t, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int y = 0; y < b.squares_y; ++y) {
    for (int x = 0; x < b.squares_x; ++x) {
      if ((x + y) % 2 == 0) texture(cv::Rect((x + 1) * t, (y + 1) * t, t, t)).setTo(cv::Scalar(0, 0, 0));
    }
  }
  // Texture row 0 is the image top, v = 1; board y grows downward in the image like
  // OpenCV's corner rows, so v = 1 - y.
  write_png_atomic(dir / "board.png", texture);
  const double s = b.square_m, x0 = -2 * s, y0 = -2 * s;  // the margin and the first square
  const double x1 = x0 + nx * s, y1 = y0 + ny * s;
  write_text(dir / "board.mtl", "newmtl board\nKd 1 1 1\nmap_Kd board.png\n");
  std::ostringstream obj;
  obj.imbue(std::locale::classic());
  obj << "mtllib board.mtl\n"
      << "v " << x0 << " " << y0 << " 0\nv " << x1 << " " << y0 << " 0\n"
      << "v " << x1 << " " << y1 << " 0\nv " << x0 << " " << y1 << " 0\n"
      << "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nvn 0 0 -1\n"
      << "usemtl board\nf 1/1/1 3/3/1 2/2/1\nf 1/1/1 4/4/1 3/3/1\n";
  write_text(dir / "board.obj", obj.str());
  const std::string xml = "<robot name='board'><link name='board'><visual><geometry><mesh filename='" +
                          xml_attribute((dir / "board.obj").string()) + "'/></geometry></visual></link></robot>";
  return model::parse_urdf(xml, dir, "board.urdf");
}

std::vector<RenderedPair> render_calibration_views(Renderer& renderer, const CalibrationBoard& b,
                                                   const PinholeCamera& camera, double baseline_m, int count,
                                                   std::uint64_t seed) {
  const Eigen::Isometry3d left = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d right = Eigen::Isometry3d::Identity();
  right.translation().x() = baseline_m;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> tilt(-0.45, 0.45), shift(-0.06, 0.06), depth(0.55, 0.8);
  // The board's centre, not its first corner, goes before the pair's midpoint.
  const Eigen::Vector3d centre(0.5 * b.squares_x * b.square_m - b.square_m, 0.5 * b.squares_y * b.square_m - b.square_m, 0);
  std::vector<RenderedPair> views;
  for (int i = 0; i < count; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(0.3 * tilt(rng), Eigen::Vector3d::UnitZ()))
                        .toRotationMatrix();
    pose.translation() = Eigen::Vector3d(0.5 * baseline_m + shift(rng), shift(rng), depth(rng)) - pose.linear() * centre;
    views.push_back({renderer.render_color(camera, left, {pose}), renderer.render_color(camera, right, {pose})});
  }
  return views;
}

}  // namespace eyehand::render
