// libFuzzer target: the stereo camera's calibration readers (rig/backends/camera/
// stereo_calibration.h) on a file of arbitrary bytes: an OpenCV FileStorage file read as
// YAML, XML or JSON (by its extension, as OpenCV picks the parser), or a ROS camera_info
// file read as both eyes of a pair.
//
// Input: the first byte picks the reader (0: OpenCV .yml, 1: OpenCV .xml, 2: OpenCV .json,
// 3: ROS .yaml), the rest is the file. The readers take a path, so the bytes are written
// to a file in a folder of this process's own.
//
// Contract checked: every failure is a std::runtime_error whose message starts with the
// file's path (the nesting limit and size limit included: OpenCV's parsers recurse once per
// level, and an input nested deeper than kMaxCalibrationNesting must never reach them); a
// calibration that reads has finite matrices of the documented sizes, a positive image size
// and a positive baseline. Anything else - a crash, a stack overflow, a sanitizer report,
// another exception (a cv::Exception escaping) - is a finding.
#include "rig/backends/camera/stereo_calibration.h"
#include "tests/fuzz/finding.h"

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

using eyehand::fuzz::finding;
namespace fs = std::filesystem;
namespace camera = eyehand::rig::camera;

const fs::path& work_dir() {
  static const fs::path dir = [] {
    std::string templ = (fs::temp_directory_path() / "eyehand_fuzz_calibration_XXXXXX").string();
    if (!mkdtemp(templ.data())) std::abort();
    return fs::path(templ);
  }();
  return dir;
}

void check(const camera::StereoCalibration& c) {
  if (c.image_size.width <= 0 || c.image_size.height <= 0) finding("a calibration with an empty image size");
  const std::pair<const cv::Mat*, cv::Size> sized[] = {{&c.K1, {3, 3}}, {&c.K2, {3, 3}}, {&c.R1, {3, 3}},
                                                       {&c.R2, {3, 3}}, {&c.P1, {4, 3}}, {&c.P2, {4, 3}}};
  for (const auto& [m, size] : sized) {
    if (m->size() != size || m->type() != CV_64F) finding("a calibration matrix of another size or type");
    if (!cv::checkRange(*m)) finding("a calibration matrix with a non-finite entry");
  }
  const double baseline = -c.P2.at<double>(0, 3) / c.P2.at<double>(0, 0);
  if (!(baseline > 0) || !std::isfinite(baseline)) finding("a calibration with a baseline that is not positive");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kNames[] = {"stereo.yml", "stereo.xml", "stereo.json", "left.yaml"};
  const int reader = data[0] % 4;
  const fs::path file = work_dir() / kNames[reader];
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    check(reader == 3 ? camera::read_ros_camera_info_pair(file, file)
                      : camera::read_opencv_stereo_calibration(file, cv::Size(640, 480)));
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(file.string(), 0) != 0) finding("error message does not start with the file:", e.what());
  } catch (const std::exception& e) {
    finding("undocumented exception:", e.what());
  }
  return 0;
}
