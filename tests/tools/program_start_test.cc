// The program loads OpenCV's image codecs and video I/O only when a command needs them
// (model/core/module_library.h): the dynamic loader's own account (LD_DEBUG=files) of
// what a run opened, not our code's, is what is checked.
#include "tests/tools/program.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <string>

namespace {

using namespace eyehand::testing;

// The loader writes "file=PATH [0];  needed by ..." for every library it opens.
bool loaded(const std::string& loader_log, const std::string& library) {
  for (std::size_t at = loader_log.find("file="); at != std::string::npos; at = loader_log.find("file=", at + 1)) {
    if (loader_log.substr(at, loader_log.find(' ', at) - at).find(library) != std::string::npos) return true;
  }
  return false;
}

// `info` reads the rig and writes no image: none of the heavy libraries is opened.
TEST(ProgramStart, ACommandWithoutImagesOrCamerasLoadsNeitherCodecsNorVideo) {
  const Result r = run("info");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Result traced = run_with_environment("LD_DEBUG=files", "info");
  ASSERT_EQ(traced.exit_code, 0) << traced.output;
  ASSERT_TRUE(loaded(traced.output, "libopencv_core")) << "the loader's log is not in the output:\n" << traced.output;
  for (const char* library : {"libopencv_imgcodecs", "libopencv_videoio", "libgdal", "libavcodec", "libgstreamer",
                              "libeyehand_image_codecs", "libeyehand_opencv_camera"}) {
    EXPECT_FALSE(loaded(traced.output, library)) << library << " was loaded by `eyehand info`";
  }
}

// `dump` writes PNG frames: the codecs module is loaded, from the build's lib/eyehand,
// and brings imgcodecs with it; video I/O is still not loaded (no camera, no MP4).
TEST(ProgramStart, WritingAnImageLoadsTheCodecsModuleAndNoVideo) {
  TempDir tmp("program_start");
  const Result traced =
      run_with_environment("LD_DEBUG=files", "dump --frames 1 --out " + quoted((tmp.path() / "dump").string()));
  ASSERT_EQ(traced.exit_code, 0) << traced.output;
  EXPECT_TRUE(loaded(traced.output, "lib/eyehand/libeyehand_image_codecs.so"));
  EXPECT_TRUE(loaded(traced.output, "libopencv_imgcodecs"));
  EXPECT_FALSE(loaded(traced.output, "libopencv_videoio"));
  EXPECT_FALSE(loaded(traced.output, "libeyehand_opencv_camera"));
  const cv::Mat left = cv::imread((tmp.path() / "dump" / "left" / "000000.png").string(), cv::IMREAD_COLOR);
  EXPECT_FALSE(left.empty()) << "the frame the module encoded does not decode with OpenCV's own reader";
}

}  // namespace
