#include "rig/backends/camera/stereo_calibration.h"

#include <opencv2/calib3d.hpp>
#include <yaml-cpp/yaml.h>

#include "model/input_file.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace eyehand::rig::camera {
namespace {
namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, const std::string& key, const std::string& problem) {
  throw std::runtime_error(file.string() + (key.empty() ? "" : ": " + key) + ": " + problem);
}

// A calibration file's text, checked before a parser sees it: a regular file within the
// size limit, nested no deeper than a calibration needs. OpenCV's FileStorage parsers
// recurse once per level, and a file nested 100,000 levels deep overflows the stack.
std::string check_calibration_text(const fs::path& file) {
  if (file.extension() == ".gz") fail(file, "", "a compressed calibration file cannot be checked before it is parsed: unpack it");
  const std::string text = model::read_input_file(file, model::InputKind::kCalibration);
  model::check_nesting_depth(text, file.string(), kMaxCalibrationNesting);
  return text;
}

// A calibration's matrices are at most 3 x 4 (distortion: 1 x 14): a matrix node that
// declares more is refused before OpenCV allocates rows x cols of it (a flipped bit in
// "rows" asked for 50 GB).
void check_matrix_size(const cv::FileNode& n, const fs::path& file, const std::string& key) {
  if (!n.isMap()) return;
  for (const char* side : {"rows", "cols"}) {
    const cv::FileNode v = n[side];
    if (v.empty()) continue;
    if (!v.isInt() || static_cast<int>(v) < 0 || static_cast<int>(v) > 64) {
      fail(file, key, std::string(side) + " must be an integer in [0, 64], a calibration matrix's size");
    }
  }
  // "dt" may carry a channel count ("3d"), which multiplies what is allocated.
  const cv::FileNode dt = n["dt"];
  if (!dt.empty()) {
    const std::string type = dt.isString() ? static_cast<std::string>(dt) : std::string();
    if (type.empty() || type.size() > 2 || (type.size() == 2 && (type[0] < '1' || type[0] > '4')))
      fail(file, key, "dt must be an element type such as d, f or 3d");
  }
    const cv::FileNode sizes = n["sizes"];  // an n-dimensional matrix
  if (!sizes.empty() && (!sizes.isSeq() || sizes.size() > 2)) fail(file, key, "sizes: a calibration matrix has two dimensions");
  for (const auto& v : sizes) {
    if (!v.isInt() || static_cast<int>(v) < 0 || static_cast<int>(v) > 64) fail(file, key, "sizes must be integers in [0, 64]");
  }
}

// `m` as CV_64F, checked to be rows x cols (cols 0: a row or column vector of any length).
cv::Mat checked(const cv::Mat& m, int rows, int cols, const fs::path& file, const std::string& key) {
  if (m.empty()) fail(file, key, "missing");
  cv::Mat d;
  m.convertTo(d, CV_64F);
  if (cols == 0) {
    if (d.rows != 1 && d.cols != 1) fail(file, key, "expected a vector of distortion coefficients");
    d = d.reshape(1, 1);
    if (d.cols != 4 && d.cols != 5 && d.cols != 8 && d.cols != 12 && d.cols != 14) {
      fail(file, key, std::to_string(d.cols) + " coefficients; OpenCV takes 4, 5, 8, 12 or 14");
    }
  } else if (d.rows != rows || d.cols != cols) {
    fail(file, key, "expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " +
                        std::to_string(d.rows) + "x" + std::to_string(d.cols));
  }
  if (!cv::checkRange(d)) fail(file, key, "has an entry that is not finite");
  return d;
}

void check_size(const cv::Size& size, const fs::path& file) {
  if (size.width <= 0 || size.height <= 0 || size.width > kMaxImageSide || size.height > kMaxImageSide) {
    fail(file, "image size", std::to_string(size.width) + "x" + std::to_string(size.height) + " is not an image size");
  }
}

void check_baseline(const StereoCalibration& c, const fs::path& file, const std::string& key) {
  const double b = -c.P2.at<double>(0, 3) / c.P2.at<double>(0, 0);
  if (!(b > 0 && std::isfinite(b))) {
    fail(file, key, "P[0][3] = " + std::to_string(c.P2.at<double>(0, 3)) +
                        " gives a baseline of " + std::to_string(b) + " m; the right camera's must be -fx B with B > 0");
  }
}

// A ROS {rows, cols, data} matrix.
cv::Mat ros_matrix(const YAML::Node& doc, const std::string& key, const fs::path& file) {
  const YAML::Node n = doc[key];
  if (!n || !n.IsMap()) fail(file, key, "missing (a map with rows, cols and data)");
  try {
    const int rows = n["rows"].as<int>(), cols = n["cols"].as<int>();
    const auto data = n["data"].as<std::vector<double>>();
    if (rows <= 0 || cols <= 0 || static_cast<std::size_t>(rows) * cols != data.size()) {
      fail(file, key, std::to_string(data.size()) + " numbers for " + std::to_string(rows) + "x" + std::to_string(cols));
    }
    return cv::Mat(rows, cols, CV_64F, const_cast<double*>(data.data())).clone();
  } catch (const YAML::Exception& e) {
    fail(file, key, std::string("expected rows, cols and a list of numbers as data (") + e.what() + ")");
  }
}

}  // namespace

StereoSpec StereoCalibration::rectified() const {
  StereoSpec s;
  s.width = image_size.width;
  s.height = image_size.height;
  s.fx = P1.at<double>(0, 0);
  s.fy = P1.at<double>(1, 1);
  s.cx = P1.at<double>(0, 2);
  s.cy = P1.at<double>(1, 2);
  s.baseline = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
  s.validate();
  return s;
}

StereoCalibration read_opencv_stereo_calibration(const fs::path& file, cv::Size fallback_size) {
  std::error_code ec;
  if (!fs::exists(file, ec)) fail(file, "", "calibration file does not exist");
  check_calibration_text(file);
  cv::FileStorage fsr;
  try {
    fsr.open(file.string(), cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    fail(file, "", std::string("not an OpenCV FileStorage file (YAML or XML): ") + e.what());
  }
  if (!fsr.isOpened()) fail(file, "", "not an OpenCV FileStorage file (YAML or XML)");
  // FileStorage asserts (cv::Exception) when a key is looked up in anything but a map.
  if (!fsr.root().isMap()) fail(file, "", "not an OpenCV FileStorage file: its top level is not a map of keys");
  auto mat = [&](const char* key) {
    cv::Mat m;
    try {
      check_matrix_size(fsr[key], file, key);
      fsr[key] >> m;
    } catch (const cv::Exception& e) {
      fail(file, key, std::string("not a matrix: ") + e.what());
    }
    return m;
  };
  StereoCalibration c;
  c.image_size = fallback_size;
  if (!fsr["image_width"].empty() && !fsr["image_height"].empty()) {
    c.image_size = {static_cast<int>(fsr["image_width"]), static_cast<int>(fsr["image_height"])};
  } else if (!fsr["imageSize"].empty()) {
    const cv::Mat size = mat("imageSize");
    if (size.total() != 2) fail(file, "imageSize", "expected [width, height]");
    cv::Mat d;
    size.convertTo(d, CV_64F);
    for (int k = 0; k < 2; ++k) {
      // Checked before the cast: a double beyond int's range does not convert.
      if (!(d.at<double>(k) >= 1 && d.at<double>(k) <= kMaxImageSide)) fail(file, "imageSize", "is not an image size");
    }
    c.image_size = {static_cast<int>(d.at<double>(0)), static_cast<int>(d.at<double>(1))};
  }
  check_size(c.image_size, file);
  c.K1 = checked(mat("M1"), 3, 3, file, "M1");
  c.D1 = checked(mat("D1"), 1, 0, file, "D1");
  c.K2 = checked(mat("M2"), 3, 3, file, "M2");
  c.D2 = checked(mat("D2"), 1, 0, file, "D2");
  checked(mat("R"), 3, 3, file, "R");
  checked(mat("T"), 3, 1, file, "T");
  c.R1 = checked(mat("R1"), 3, 3, file, "R1");
  c.R2 = checked(mat("R2"), 3, 3, file, "R2");
  c.P1 = checked(mat("P1"), 3, 4, file, "P1");
  c.P2 = checked(mat("P2"), 3, 4, file, "P2");
  check_baseline(c, file, "P2");
  return c;
}

StereoCalibration read_ros_camera_info_pair(const fs::path& left, const fs::path& right) {
  StereoCalibration c;
  cv::Mat* intrinsics[2] = {&c.K1, &c.K2};
  cv::Mat* distortion[2] = {&c.D1, &c.D2};
  cv::Mat* rectification[2] = {&c.R1, &c.R2};
  cv::Mat* projection[2] = {&c.P1, &c.P2};
  const fs::path files[2] = {left, right};
  for (int eye = 0; eye < 2; ++eye) {
    const fs::path& file = files[eye];
    std::error_code ec;
    if (!fs::exists(file, ec)) fail(file, "", "camera_info file does not exist");
    YAML::Node doc;
    try {
      doc = YAML::Load(check_calibration_text(file));
    } catch (const YAML::Exception& e) {
      fail(file, "", std::string("not YAML: ") + e.what());
    }
    if (!doc.IsMap()) fail(file, "", "not a camera_info map");
    cv::Size size;
    try {
      size = {doc["image_width"].as<int>(), doc["image_height"].as<int>()};
    } catch (const YAML::Exception&) {
      fail(file, "image_width / image_height", "missing or not integers");
    }
    check_size(size, file);
    if (eye == 1 && size != c.image_size) {
      fail(file, "image_width / image_height", "the right camera's size differs from the left camera's");
    }
    c.image_size = size;
    *intrinsics[eye] = checked(ros_matrix(doc, "camera_matrix", file), 3, 3, file, "camera_matrix");
    *distortion[eye] = checked(ros_matrix(doc, "distortion_coefficients", file), 1, 0, file, "distortion_coefficients");
    *rectification[eye] = checked(ros_matrix(doc, "rectification_matrix", file), 3, 3, file, "rectification_matrix");
    *projection[eye] = checked(ros_matrix(doc, "projection_matrix", file), 3, 4, file, "projection_matrix");
  }
  check_baseline(c, right, "projection_matrix");
  return c;
}

RectificationMaps rectification_maps(const StereoCalibration& c) {
  RectificationMaps m;
  cv::initUndistortRectifyMap(c.K1, c.D1, c.R1, c.P1.colRange(0, 3), c.image_size, CV_16SC2, m.left_x, m.left_y);
  cv::initUndistortRectifyMap(c.K2, c.D2, c.R2, c.P2.colRange(0, 3), c.image_size, CV_16SC2, m.right_x, m.right_y);
  return m;
}

}  // namespace eyehand::rig::camera
