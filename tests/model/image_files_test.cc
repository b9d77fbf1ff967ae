// Image files through the codecs module (model/image_files/image_files.h), checked against
// OpenCV's own reader linked into this test, and the module loader's errors
// (model/core/module_library.h).
#include "model/core/module_library.h"
#include "model/image_files/image_files.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <random>
#include <stdexcept>
#include <string>

namespace {

using eyehand::testing::TempDir;

cv::Mat noise_image(int rows, int cols, unsigned seed) {
  cv::Mat image(rows, cols, CV_8UC3);
  std::mt19937 rng(seed);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      for (int c = 0; c < 3; ++c) image.at<cv::Vec3b>(y, x)[c] = static_cast<unsigned char>(rng() & 0xff);
  return image;
}

bool same(const cv::Mat& a, const cv::Mat& b) { return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0; }

TEST(ImageFiles, APngWrittenThroughTheModuleReadsBackBitForBitInOpenCvAndInTheModule) {
  TempDir tmp("image_files");
  const cv::Mat image = noise_image(37, 53, 7);
  const auto file = tmp.path() / "noise.png";
  eyehand::write_png_atomic(file, image);
  EXPECT_TRUE(same(cv::imread(file.string(), cv::IMREAD_COLOR), image));
  EXPECT_TRUE(same(eyehand::read_image(file), image));
}

TEST(ImageFiles, EncodingAgreesWithOpenCvsEncoderByteForByte) {
  const cv::Mat image = noise_image(16, 24, 3);
  for (const char* extension : {".png", ".jpg", ".bmp"}) {
    std::vector<unsigned char> ours, theirs;
    ASSERT_TRUE(eyehand::encode_image(extension, image, ours)) << extension;
    ASSERT_TRUE(cv::imencode(extension, image, theirs)) << extension;
    EXPECT_EQ(ours, theirs) << extension;
  }
}

TEST(ImageFiles, AMissingOrBrokenFileReadsAsEmptyAndAnEmptyImageIsNotWritten) {
  TempDir tmp("image_files");
  EXPECT_TRUE(eyehand::read_image(tmp.path() / "absent.png").empty());
  const auto broken = tmp.path() / "broken.png";
  eyehand::write_file_atomic(broken, std::string("\x89PNG\r\n\x1a\n not a png"));
  EXPECT_TRUE(eyehand::read_image(broken).empty());
  try {
    eyehand::write_png_atomic(tmp.path() / "empty.png", cv::Mat());
    FAIL() << "an empty image was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("empty.png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "empty.png"));
}

void anchor() {}

TEST(ModuleLibrary, AMissingModuleIsNamedWithEveryFolderLookedIn) {
  try {
    eyehand::module_entry("libeyehand_no_such_module.so", "entry", reinterpret_cast<const void*>(&anchor));
    FAIL() << "a module that does not exist was loaded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("libeyehand_no_such_module.so"), std::string::npos) << what;
    EXPECT_NE(what.find("lib/eyehand"), std::string::npos) << what;  // beside this test's own folder
  }
}

TEST(ModuleLibrary, AModuleWithoutTheEntryAskedForIsNamed) {
  try {
    eyehand::module_entry("libeyehand_image_codecs.so", "no_such_entry", reinterpret_cast<const void*>(&anchor));
    FAIL() << "an entry that does not exist was found";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("libeyehand_image_codecs.so has no entry 'no_such_entry'"), std::string::npos) << what;
  }
  // The entry the library uses is there.
  EXPECT_NE(eyehand::module_entry("libeyehand_image_codecs.so", "eyehand_image_codecs_v1", reinterpret_cast<const void*>(&anchor)),
            nullptr);
}

}  // namespace
