#include "rig/backends/camera/stereo_calibration.h"
#include "model/core/number_text.h"

#include <opencv2/calib3d.hpp>
#include <yaml-cpp/yaml.h>

#include "model/input_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace eyehand::rig::camera {
namespace {
namespace fs = std::filesystem;

// Files keep 6 to 17 significant digits: a rotation read back from 6 is orthonormal to
// about 1e-6, and anything a calibration wrote is far inside these.
constexpr double kRotationTolerance = 1e-4;
constexpr double kRelativeTolerance = 1e-4;

[[noreturn]] void fail(const fs::path& file, const std::string& key, const std::string& problem) {
  throw std::runtime_error(file.string() + (key.empty() ? "" : ": " + key) + ": " + problem);
}


// FileStorage's YAML reader never returns when a top-level sequence follows another
// document's end: after "---" standing alone or glued to text ("---JL:2", which it takes
// for a marker; three shapes found by fuzz_calibration), or after "..." (found by trying
// variants of those); nor when an indented top-level sequence is broken by a line at
// column 0 (" -N", "x", " - A": found by the fuzz smoke run). A map at the top level
// never hung. A calibration is one document whose top level is a map: OpenCV writes
// "%YAML:1.0" and one "---" before its keys, ROS's camera_info is a map, and so are the
// XML and JSON forms. So, before the parser sees the text: a
// marker stands alone or before a space, at most one "---" comes before any content,
// nothing follows a "...", and the first content is not a sequence.
void check_one_map_document(const std::string& text, const fs::path& file) {
  std::size_t line = 1, began = 0, end_line = 0;
  bool first_content = true;
  for (std::size_t at = 0; at < text.size(); ++line) {
    const std::size_t eol = std::min(text.find('\n', at), text.size());
    const std::string_view l(text.data() + at, eol - at);
    at = eol + 1;
    const std::size_t first = l.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || l[first] == '#') continue;  // blank or a comment
    const std::string where = "line " + std::to_string(line) + ": ";
    if (end_line != 0)
      fail(file, "", where + "text after the document's end (\"...\" on line " + std::to_string(end_line) +
                         "): a calibration file holds one document");
    const bool marker = l.substr(0, 3) == "---" || l.substr(0, 3) == "...";
    if (marker && l.size() > 3 && std::string_view(" \t\r").find(l[3]) == std::string_view::npos)
      fail(file, "", where + "a document marker \"" + std::string(l.substr(0, 3)) + "\" must stand alone or before a space");
    if (marker && l[0] == '.') {
      end_line = line;
      continue;
    }
    if (marker) {
      if (began != 0)
        fail(file, "", where + "a second document begins (the first began on line " + std::to_string(began) +
                           "): a calibration file holds one document");
      began = line;
      continue;
    }
    if (first == 0 && l[0] == '%') continue;  // a directive (%YAML:1.0)
    // OpenCV takes any "-" there for a sequence item ("-N" too), and a key may not start with one.
    if (first_content && (l[first] == '[' || l[first] == '-'))
      fail(file, "", where + "the top level is a sequence; a calibration is a map of keys (M1, D1, ...)");
    first_content = false;
    if (began == 0) began = line;
  }
}

// FileStorage's XML reader reads past the end of the text when a file ends just after an
// attribute's "=" (a null read, found by fuzz_calibration: "<?xml ver3ion="). In XML every
// attribute value is quoted, so outside comments an "=" inside a tag must be followed by
// a quote, and a file may not end inside a tag or a quoted value.
void check_xml_attributes(const std::string& text, const fs::path& file) {
  const std::size_t start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || text[start] != '<') return;  // not the XML form
  std::size_t line = 1, tag_line = 0;
  bool in_tag = false;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (!in_tag) {
      if (c != '<') continue;
      if (text.compare(i, 4, "<!--") == 0) {  // a comment: skipped whole
        const std::size_t end = text.find("-->", i + 4);
        if (end == std::string::npos) fail(file, "", "line " + std::to_string(line) + ": a comment that never ends");
        line += static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
        i = end + 2;
        continue;
      }
      in_tag = true, tag_line = line;
    } else if (c == '>') {
      in_tag = false;
    } else if (c == '=') {
      const std::size_t value = text.find_first_not_of(" \t\r\n", i + 1);
      if (value == std::string::npos || (text[value] != '"' && text[value] != '\''))
        fail(file, "", "line " + std::to_string(line) + ": an attribute's value must be quoted");
      const std::size_t close = text.find(text[value], value + 1);
      if (close == std::string::npos) fail(file, "", "line " + std::to_string(line) + ": a quoted value that never ends");
      line += static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i), text.begin() + static_cast<std::ptrdiff_t>(close), '\n'));
      i = close;
    }
  }
  if (in_tag) fail(file, "", "line " + std::to_string(tag_line) + ": the file ends inside a tag");
}

// A calibration file's text, checked before a parser sees it: a regular file within the
// size limit, nested no deeper than a calibration needs. OpenCV's FileStorage parsers
// recurse once per level, and a file nested 100,000 levels deep overflows the stack.
std::string check_calibration_text(const fs::path& file) {
  if (file.extension() == ".gz") fail(file, "", "a compressed calibration file cannot be checked before it is parsed: unpack it");
  const std::string text = model::read_input_file(file, model::InputKind::kCalibration);
  model::check_nesting_depth(text, file.string(), kMaxCalibrationNesting);
  // FileStorage's YAML reader takes a NUL inside a key for the key's end and then asks
  // std::string for a negative length (std::length_error out of FileStorage::open).
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    fail(file, "", "byte " + std::to_string(nul) + " is NUL: a calibration file is text");
  check_one_map_document(text, file);
  check_xml_attributes(text, file);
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
  } else if (d.rows != rows || d.cols != cols) {
    fail(file, key, "expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " +
                        std::to_string(d.rows) + "x" + std::to_string(d.cols));
  }
  if (!cv::checkRange(d)) fail(file, key, "has an entry that is not finite");
  return d;
}

void check_distortion(const cv::Mat& d, DistortionModel model, const fs::path& file, const std::string& key) {
  if (model == DistortionModel::kFisheye) {
    if (d.cols != 4) fail(file, key, std::to_string(d.cols) + " coefficients; the fisheye model takes 4 (k1 k2 k3 k4)");
  } else if (d.cols != 4 && d.cols != 5 && d.cols != 8 && d.cols != 12 && d.cols != 14) {
    fail(file, key, std::to_string(d.cols) + " coefficients; OpenCV takes 4, 5, 8, 12 or 14");
  }
}

bool near(double a, double b, double scale) { return std::abs(a - b) <= kRelativeTolerance * scale; }

// A camera matrix [fx s cx; 0 fy cy; 0 0 1] of an image of `size`.
void check_intrinsics(const cv::Mat& K, cv::Size size, const fs::path& file, const std::string& key) {
  const double fx = K.at<double>(0, 0), fy = K.at<double>(1, 1), cx = K.at<double>(0, 2), cy = K.at<double>(1, 2);
  if (!(fx > 0)) fail(file, key, "fx (row 0, column 0) = " + exact_number(fx) + ": a focal length must be positive");
  if (!(fy > 0)) fail(file, key, "fy (row 1, column 1) = " + exact_number(fy) + ": a focal length must be positive");
  if (K.at<double>(1, 0) != 0 || K.at<double>(2, 0) != 0 || K.at<double>(2, 1) != 0 || K.at<double>(2, 2) != 1) {
    fail(file, key, "expected [fx s cx; 0 fy cy; 0 0 1], got a lower row of [" + exact_number(K.at<double>(1, 0)) + "; " +
                        exact_number(K.at<double>(2, 0)) + " " + exact_number(K.at<double>(2, 1)) + " " + exact_number(K.at<double>(2, 2)) + "]");
  }
  if (!(cx >= -0.5 && cx <= size.width - 0.5)) {
    fail(file, key, "cx = " + exact_number(cx) + " px lies outside the " + std::to_string(size.width) + " px wide image");
  }
  if (!(cy >= -0.5 && cy <= size.height - 0.5)) {
    fail(file, key, "cy = " + exact_number(cy) + " px lies outside the " + std::to_string(size.height) + " px high image");
  }
}

void check_rotation(const cv::Mat& R, const fs::path& file, const std::string& key) {
  const double off = cv::norm(R.t() * R - cv::Mat::eye(3, 3, CV_64F), cv::NORM_INF);
  if (!(off <= kRotationTolerance)) {
    fail(file, key, "not a rotation: R^T R differs from the identity by up to " + exact_number(off));
  }
  const double det = cv::determinant(R);
  if (!(det > 0)) fail(file, key, "not a rotation: its determinant is " + exact_number(det) + " (a reflection), not +1");
}

// A rectified projection [f 0 cx tx; 0 f' cy 0; 0 0 1 0] of an image of `size`.
void check_projection(const cv::Mat& P, cv::Size size, const fs::path& file, const std::string& key) {
  check_intrinsics(P.colRange(0, 3), size, file, key);
  if (P.at<double>(0, 1) != 0) fail(file, key, "skew (row 0, column 1) = " + exact_number(P.at<double>(0, 1)) + ": a rectified projection has none");
  if (P.at<double>(1, 3) != 0 || P.at<double>(2, 3) != 0) {
    fail(file, key, "P[1][3] = " + exact_number(P.at<double>(1, 3)) + ", P[2][3] = " + exact_number(P.at<double>(2, 3)) +
                        ": only a horizontal pair (both 0) is supported");
  }
}

// P1 and P2 one rectified pinhole, the left eye at the origin, a positive baseline.
void check_rectified_pair(const StereoCalibration& c, const fs::path& left_file, const std::string& p1_key,
                          const fs::path& right_file, const std::string& p2_key) {
  check_projection(c.P1, c.image_size, left_file, p1_key);
  check_projection(c.P2, c.image_size, right_file, p2_key);
  if (c.P1.at<double>(0, 3) != 0) {
    fail(left_file, p1_key, "P[0][3] = " + exact_number(c.P1.at<double>(0, 3)) + ": the left eye's rectified camera must be at the origin (0)");
  }
  const double f = c.P1.at<double>(0, 0);
  const char* names[] = {"fx", "fy", "cx", "cy"};
  const int rows[] = {0, 1, 0, 1}, cols[] = {0, 1, 2, 2};
  for (int i = 0; i < 4; ++i) {
    const double a = c.P1.at<double>(rows[i], cols[i]), b = c.P2.at<double>(rows[i], cols[i]);
    if (!near(a, b, f)) {
      fail(right_file, p2_key, std::string(names[i]) + " = " + exact_number(b) + " differs from the left's " + exact_number(a) +
                                   ": a rectified pair shares one pinhole (rectify with CALIB_ZERO_DISPARITY)");
    }
  }
  const double b = -c.P2.at<double>(0, 3) / c.P2.at<double>(0, 0);
  if (!(b > 0 && std::isfinite(b))) {
    fail(right_file, p2_key, "P[0][3] = " + exact_number(c.P2.at<double>(0, 3)) + " gives a baseline of " + exact_number(b) +
                                 " m; the right camera's must be -fx B with B > 0");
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

void check_size(const cv::Size& size, const fs::path& file) {
  if (size.width <= 0 || size.height <= 0 || size.width > kMaxImageSide || size.height > kMaxImageSide) {
    fail(file, "image size", std::to_string(size.width) + "x" + std::to_string(size.height) + " is not an image size");
  }
}

DistortionModel model_from_name(const std::string& name, const fs::path& file, const std::string& key) {
  if (name.empty() || name == "plumb_bob" || name == "rational_polynomial" || name == "polynomial") {
    return DistortionModel::kPolynomial;
  }
  if (name == "fisheye" || name == "equidistant") return DistortionModel::kFisheye;
  fail(file, key, "unknown distortion model '" + name + "' (plumb_bob, rational_polynomial, fisheye or equidistant)");
}

// A ROS camera_info file: one eye.
struct RosCameraInfo {
  cv::Size size;
  DistortionModel model = DistortionModel::kPolynomial;
  cv::Mat K, D, R, P;
};

RosCameraInfo read_ros_camera_info(const fs::path& file, const YAML::Node& doc) {
  RosCameraInfo info;
  try {
    info.size = {doc["image_width"].as<int>(), doc["image_height"].as<int>()};
  } catch (const YAML::Exception&) {
    fail(file, "image_width / image_height", "missing or not integers");
  }
  check_size(info.size, file);
  std::string model;
  if (doc["distortion_model"]) {
    try {
      model = doc["distortion_model"].as<std::string>();
    } catch (const YAML::Exception&) {
      fail(file, "distortion_model", "expected a name");
    }
  }
  info.model = model_from_name(model, file, "distortion_model");
  info.K = checked(ros_matrix(doc, "camera_matrix", file), 3, 3, file, "camera_matrix");
  check_intrinsics(info.K, info.size, file, "camera_matrix");
  info.D = checked(ros_matrix(doc, "distortion_coefficients", file), 1, 0, file, "distortion_coefficients");
  check_distortion(info.D, info.model, file, "distortion_coefficients");
  info.R = checked(ros_matrix(doc, "rectification_matrix", file), 3, 3, file, "rectification_matrix");
  check_rotation(info.R, file, "rectification_matrix");
  info.P = checked(ros_matrix(doc, "projection_matrix", file), 3, 4, file, "projection_matrix");
  return info;
}

YAML::Node load_yaml(const fs::path& file, const char* what) {
  std::error_code ec;
  if (!fs::exists(file, ec)) fail(file, "", std::string(what) + " file does not exist");
  YAML::Node doc;
  try {
    doc = YAML::Load(check_calibration_text(file));
  } catch (const YAML::Exception& e) {
    fail(file, "", std::string("not YAML: ") + e.what());
  }
  if (!doc.IsMap()) fail(file, "", std::string("not a ") + what + " map");
  return doc;
}

cv::FileStorage open_storage(const fs::path& file) {
  std::error_code ec;
  // A file that is there but not a regular file (a named pipe) is named by the check.
  if (!fs::exists(file, ec)) fail(file, "", "calibration file does not exist");
  check_calibration_text(file);
  cv::FileStorage fsr;
  try {
    fsr.open(file.string(), cv::FileStorage::READ);
  } catch (const std::exception& e) {  // cv::Exception, and what OpenCV's parsers let escape
    fail(file, "", std::string("not an OpenCV FileStorage file (YAML or XML): ") + e.what());
  }
  if (!fsr.isOpened()) fail(file, "", "not an OpenCV FileStorage file (YAML or XML)");
  // FileStorage asserts (cv::Exception) when a key is looked up in anything but a map.
  if (!fsr.root().isMap()) fail(file, "", "not an OpenCV FileStorage file: its top level is not a map of keys");
  return fsr;
}

cv::Mat storage_matrix(const cv::FileStorage& fsr, const fs::path& file, const char* key) {
  cv::Mat m;
  try {
    check_matrix_size(fsr[key], file, key);
    fsr[key] >> m;
  } catch (const cv::Exception& e) {
    fail(file, key, std::string("not a matrix: ") + e.what());
  }
  return m;
}

// image_width / image_height, or imageSize [w, h], or the fallback.
cv::Size storage_size(const cv::FileStorage& fsr, const fs::path& file, cv::Size fallback) {
  cv::Size size = fallback;
  if (!fsr["image_width"].empty() && !fsr["image_height"].empty()) {
    size = {static_cast<int>(fsr["image_width"]), static_cast<int>(fsr["image_height"])};
  } else if (!fsr["imageSize"].empty()) {
    const cv::Mat m = storage_matrix(fsr, file, "imageSize");
    if (m.total() != 2) fail(file, "imageSize", "expected [width, height]");
    cv::Mat d;
    m.convertTo(d, CV_64F);
    for (int k = 0; k < 2; ++k) {
      // Checked before the cast: a double beyond int's range does not convert.
      if (!(d.at<double>(k) >= 1 && d.at<double>(k) <= kMaxImageSide)) fail(file, "imageSize", "is not an image size");
    }
    size = {static_cast<int>(d.at<double>(0)), static_cast<int>(d.at<double>(1))};
  }
  check_size(size, file);
  return size;
}

DistortionModel storage_model(const cv::FileStorage& fsr, const fs::path& file) {
  const cv::FileNode n = fsr["distortion_model"];
  if (n.empty()) return DistortionModel::kPolynomial;
  if (!n.isString()) fail(file, "distortion_model", "expected a name");
  return model_from_name(n.string(), file, "distortion_model");
}

void undistort_map(DistortionModel model, const cv::Mat& K, const cv::Mat& D, const cv::Mat& R, const cv::Mat& P,
                   cv::Size size, cv::Mat& x, cv::Mat& y) {
  if (model == DistortionModel::kFisheye) {
    cv::fisheye::initUndistortRectifyMap(K, D, R, P, size, CV_16SC2, x, y);
  } else {
    cv::initUndistortRectifyMap(K, D, R, P, size, CV_16SC2, x, y);
  }
}

}  // namespace

const char* distortion_model_name(DistortionModel model) {
  return model == DistortionModel::kFisheye ? "fisheye" : "polynomial";
}

StereoSpec StereoCalibration::rectified() const {
  StereoSpec s;
  s.width = image_size.width;
  s.height = image_size.height;
  s.fx = P1.at<double>(0, 0);
  s.fy = P1.at<double>(1, 1);
  s.cx = P1.at<double>(0, 2);
  s.cy = P1.at<double>(1, 2);
  s.baseline_m = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
  s.validate();
  return s;
}

CameraSpec MonoCalibration::undistorted() const {
  CameraSpec s{image_size.width, image_size.height, P.at<double>(0, 0), P.at<double>(1, 1), P.at<double>(0, 2),
               P.at<double>(1, 2)};
  s.validate();
  return s;
}

StereoCalibration read_opencv_stereo_calibration(const fs::path& file, cv::Size fallback_size) {
  const cv::FileStorage fsr = open_storage(file);
  auto mat = [&](const char* key, int rows, int cols) { return checked(storage_matrix(fsr, file, key), rows, cols, file, key); };
  StereoCalibration c;
  c.image_size = storage_size(fsr, file, fallback_size);
  c.model = storage_model(fsr, file);
  c.K1 = mat("M1", 3, 3);
  check_intrinsics(c.K1, c.image_size, file, "M1");
  c.D1 = mat("D1", 1, 0);
  check_distortion(c.D1, c.model, file, "D1");
  c.K2 = mat("M2", 3, 3);
  check_intrinsics(c.K2, c.image_size, file, "M2");
  c.D2 = mat("D2", 1, 0);
  check_distortion(c.D2, c.model, file, "D2");
  const cv::Mat R = mat("R", 3, 3), T = mat("T", 3, 1);
  check_rotation(R, file, "R");
  c.R1 = mat("R1", 3, 3);
  check_rotation(c.R1, file, "R1");
  c.R2 = mat("R2", 3, 3);
  check_rotation(c.R2, file, "R2");
  const double mismatch = cv::norm(c.R2 * R - c.R1, cv::NORM_INF);
  if (!(mismatch <= 10 * kRotationTolerance)) {
    fail(file, "R2", "R2 R differs from R1 by up to " + exact_number(mismatch) +
                         ": the two eyes would not be rectified to one orientation (R1, R2 and R are not from one stereoRectify)");
  }
  c.P1 = mat("P1", 3, 4);
  c.P2 = mat("P2", 3, 4);
  check_rectified_pair(c, file, "P1", file, "P2");
  const double b = -c.P2.at<double>(0, 3) / c.P2.at<double>(0, 0), t = cv::norm(T);
  if (!near(b, t, t)) {
    fail(file, "P2", "P[0][3] / fx gives a baseline of " + exact_number(b) + " m, T one of |T| = " + exact_number(t) +
                         " m: P2 and T are not from one calibration");
  }
  return c;
}

StereoCalibration read_ros_camera_info_pair(const fs::path& left, const fs::path& right) {
  const RosCameraInfo l = read_ros_camera_info(left, load_yaml(left, "camera_info"));
  const RosCameraInfo r = read_ros_camera_info(right, load_yaml(right, "camera_info"));
  if (r.size != l.size) fail(right, "image_width / image_height", "the right camera's size differs from the left camera's");
  if (r.model != l.model) fail(right, "distortion_model", "the right camera's model differs from the left camera's");
  StereoCalibration c;
  c.image_size = l.size;
  c.model = l.model;
  c.K1 = l.K, c.D1 = l.D, c.R1 = l.R, c.P1 = l.P;
  c.K2 = r.K, c.D2 = r.D, c.R2 = r.R, c.P2 = r.P;
  check_rectified_pair(c, left, "projection_matrix", right, "projection_matrix");
  return c;
}

MonoCalibration read_mono_calibration(const fs::path& file) {
  MonoCalibration c;
  // ROS camera_info files are plain YAML with a projection_matrix; anything else is
  // read as OpenCV FileStorage (its YAML starts with a %YAML:1.0 directive yaml-cpp refuses).
  const std::string text = check_calibration_text(file);
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const std::exception&) {
  }
  if (doc.IsMap() && doc["projection_matrix"]) {
    const RosCameraInfo info = read_ros_camera_info(file, doc);
    check_projection(info.P, info.size, file, "projection_matrix");
    c.image_size = info.size, c.model = info.model, c.K = info.K, c.D = info.D, c.R = info.R, c.P = info.P;
    return c;
  }
  const cv::FileStorage fsr = open_storage(file);
  c.image_size = storage_size(fsr, file, cv::Size(0, 0));
  c.model = storage_model(fsr, file);
  c.K = checked(storage_matrix(fsr, file, "camera_matrix"), 3, 3, file, "camera_matrix");
  check_intrinsics(c.K, c.image_size, file, "camera_matrix");
  c.D = checked(storage_matrix(fsr, file, "distortion_coefficients"), 1, 0, file, "distortion_coefficients");
  check_distortion(c.D, c.model, file, "distortion_coefficients");
  c.R = cv::Mat::eye(3, 3, CV_64F);
  cv::hconcat(c.K, cv::Mat::zeros(3, 1, CV_64F), c.P);
  c.P.at<double>(0, 1) = 0;  // the undistorted pinhole has no skew
  return c;
}

RectificationMaps rectification_maps(const StereoCalibration& c) {
  RectificationMaps m;
  undistort_map(c.model, c.K1, c.D1, c.R1, c.P1.colRange(0, 3), c.image_size, m.left_x, m.left_y);
  undistort_map(c.model, c.K2, c.D2, c.R2, c.P2.colRange(0, 3), c.image_size, m.right_x, m.right_y);
  return m;
}

RectificationMaps undistortion_maps(const MonoCalibration& c) {
  RectificationMaps m;
  undistort_map(c.model, c.K, c.D, c.R, c.P.colRange(0, 3), c.image_size, m.left_x, m.left_y);
  return m;
}

}  // namespace eyehand::rig::camera
