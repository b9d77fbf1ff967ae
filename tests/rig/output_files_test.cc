// Output files appear whole or not at all, and an output folder is never reused
// silently (model/core/atomic_file.h, rig/output_folder.h).
#include "tests/rig/rig_test_support.h"

#include "model/core/atomic_file.h"
#include "model/image_files/image_files.h"
#include "rig/output_folder.h"

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <sstream>

namespace eyehand::rig::testing {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

TEST(OutputFiles, AStreamIsInvisibleUntilCommitted) {
  TempDir tmp("stream");
  const fs::path file = tmp.path() / "rows.csv";
  {
    AtomicFileStream out(file);
    out << "a,b\n" << 1 << ',' << 2.5 << '\n';
    EXPECT_FALSE(fs::exists(file)) << "not under its final name before commit()";
    EXPECT_TRUE(fs::exists(partial_path(file)));
    out.commit();
  }
  EXPECT_EQ(read(file), "a,b\n1,2.5\n");
  EXPECT_FALSE(fs::exists(partial_path(file)));
}

TEST(OutputFiles, AnAbandonedStreamLeavesNothing) {
  TempDir tmp("abandoned");
  const fs::path file = tmp.path() / "rows.csv";
  {
    AtomicFileStream out(file);
    out << "half a row";
  }
  EXPECT_EQ(entries(tmp.path()), 0u);
}

TEST(OutputFiles, AnUnwritableFileIsNamed) {
  try {
    AtomicFileStream out("/nonexistent/folder/rows.csv");
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/folder/.rows.csv.partial"), std::string::npos) << e.what();
  }
}

TEST(OutputFiles, PngAndCopyArePublishedWhole) {
  TempDir tmp("png");
  cv::Mat image(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));
  write_png_atomic(tmp.path() / "a.png", image);
  const cv::Mat back = cv::imread((tmp.path() / "a.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(cv::norm(image, back, cv::NORM_INF), 0.0);
  copy_file_atomic(tmp.path() / "a.png", tmp.path() / "b.png");
  EXPECT_EQ(read(tmp.path() / "a.png"), read(tmp.path() / "b.png"));
  EXPECT_EQ(entries(tmp.path()), 2u) << "no temporary left";
  EXPECT_THROW(write_png_atomic(tmp.path() / "c.png", cv::Mat()), std::runtime_error);
}

TEST(OutputFolder, CreatedWhenAbsentUsedWhenEmpty) {
  TempDir tmp("folder");
  {
    const OutputFolder folder = prepare_output_folder(tmp.path() / "new" / "deeper", false);
    EXPECT_TRUE(fs::is_directory(tmp.path() / "new" / "deeper"));
    std::ofstream(tmp.path() / "new" / "deeper" / "written") << "x";  // the run wrote something
  }
  fs::remove(tmp.path() / "new" / "deeper" / "written");
  const OutputFolder again = prepare_output_folder(tmp.path() / "new" / "deeper", false);  // empty: fine
}

TEST(OutputFolder, NonEmptyIsRefusedUnlessForcedAndForceLeavesNoStaleFile) {
  TempDir tmp("nonempty");
  const fs::path dir = tmp.path() / "out";
  fs::create_directories(dir / "frames");
  std::ofstream(dir / "frames" / "000099.png") << "stale";
  try {
    (void)prepare_output_folder(dir, false);
    FAIL() << "a non-empty folder was accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--out '" + dir.string() + "'"), std::string::npos) << what;
    EXPECT_NE(what.find("--force"), std::string::npos) << "says how to go on: " << what;
  }
  EXPECT_TRUE(fs::exists(dir / "frames" / "000099.png")) << "nothing removed without --force";
  const OutputFolder forced = prepare_output_folder(dir, true);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_EQ(entries(dir), 0u);
}

TEST(OutputFolder, AFileOrTheCurrentFolderIsRefused) {
  TempDir tmp("file");
  std::ofstream(tmp.path() / "plain") << "x";
  EXPECT_THROW((void)prepare_output_folder(tmp.path() / "plain", true), std::runtime_error);
  const fs::path here = fs::current_path();
  fs::current_path(tmp.path());
  EXPECT_THROW((void)prepare_output_folder(tmp.path(), true), std::runtime_error);
  EXPECT_TRUE(fs::exists(tmp.path() / "plain")) << "the current folder is never emptied";
  fs::current_path(here);
}

}  // namespace
}  // namespace eyehand::rig::testing
