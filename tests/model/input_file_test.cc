// The input layer every reader goes through (model/input_file.h): special files are
// refused by name without blocking, each kind has a size limit, and the nesting depth of
// YAML and XML is measured before a recursive parser sees it.
#include "model/input_file.h"

#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <string>

namespace eyehand::model {
namespace {

using eyehand::testing::TempDir;
namespace fs = std::filesystem;

std::string refusal(const fs::path& file, InputKind kind) {
  try {
    read_input_file(file, kind);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, AFifoIsRefusedByNameWithoutWaitingForAWriter) {
  TempDir tmp("input_fifo");
  const fs::path fifo = tmp.path() / "rig.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string why = refusal(fifo, InputKind::kRigDescription);  // a blocking open() would never return
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_NE(why.find(fifo.string()), std::string::npos) << why;
  EXPECT_NE(why.find("named pipe (FIFO)"), std::string::npos) << why;
  EXPECT_THROW(check_input_file(fifo, InputKind::kImage), InputError);
}

TEST(InputFile, DevZeroAndAFolderAreRefusedByName) {
  const std::string zero = refusal("/dev/zero", InputKind::kUrdf);  // read whole, it would fill memory
  EXPECT_NE(zero.find("/dev/zero: is a character device, not a regular file"), std::string::npos) << zero;
  TempDir tmp("input_dir");
  EXPECT_NE(refusal(tmp.path(), InputKind::kCsv).find("is a folder"), std::string::npos);
  EXPECT_NE(refusal(tmp.path() / "absent.csv", InputKind::kCsv).find("No such file"), std::string::npos);
}

TEST(InputFile, AFileAboveItsKindsLimitIsRefusedWithTheLimit) {
  TempDir tmp("input_size");
  const fs::path big = tmp.path() / "big.yaml";
  std::ofstream(big) << std::string(max_input_bytes(InputKind::kRigDescription) + 1, '#');
  const std::string why = refusal(big, InputKind::kRigDescription);
  EXPECT_NE(why.find(big.string()), std::string::npos) << why;
  EXPECT_NE(why.find("above the limit of 1 MiB for a rig description"), std::string::npos) << why;
  // The same bytes are fine as a kind with a larger limit, and come back whole.
  EXPECT_EQ(read_input_file(big, InputKind::kUrdf).size(), max_input_bytes(InputKind::kRigDescription) + 1);
}

TEST(InputFile, NestingDepthOfYamlFlowAndBlockStructure) {
  EXPECT_EQ(yaml_nesting_depth(""), 0);
  // A line's indentation level, plus one for each "- ", "? " or ": " on it (an
  // over-count: a lenient parser may nest "a: b: c" on one line), plus open brackets.
  EXPECT_EQ(yaml_nesting_depth("a: 1\nb: 2\n"), 2);
  EXPECT_EQ(yaml_nesting_depth("M1: [1, 2, 3]\n"), 3);
  EXPECT_EQ(yaml_nesting_depth("a:\n  b:\n    c: [[1]]\n"), 6);
  EXPECT_EQ(yaml_nesting_depth("- - - x\n"), 4);
  EXPECT_EQ(yaml_nesting_depth("a: '[[[[[['\nb: \"{{{{\"\n"), 2) << "brackets in quotes do not nest";
  const std::string deep = "M1: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_EQ(yaml_nesting_depth(deep), 100002);
  EXPECT_THROW(check_nesting_depth(deep, "cal.yml", 64), std::runtime_error);
}

TEST(InputFile, NestingDepthOfXmlElements) {
  EXPECT_EQ(xml_nesting_depth("<?xml version=\"1.0\"?>\n<a><b/><c x=\"<d>\">text</c></a>"), 2);
  EXPECT_EQ(xml_nesting_depth("<a><!-- <b><c><d> --><![CDATA[<e><f>]]></a>"), 1);
  std::string deep = "<?xml version=\"1.0\"?><opencv_storage>";
  for (int i = 0; i < 100000; ++i) deep += "<M1>";
  try {
    check_nesting_depth(deep, "cal.xml", 64);
    FAIL() << "a 100,000-deep XML passed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cal.xml: nested 100001 levels deep (XML), above the limit of 64"), std::string::npos)
        << e.what();
  }
}

TEST(InputFile, EchoedValuesAreCutAndEscaped) {
  EXPECT_EQ(quote_for_message("abc"), "abc");
  EXPECT_EQ(quote_for_message("a\nb\x1b[31m\xff"), "a\\nb\\x1b[31m\\xff");
  const std::string cell(5'000'000, '7');  // a cell of megabytes, echoed in 80 characters
  const std::string shown = quote_for_message(cell);
  EXPECT_EQ(shown, std::string(80, '7') + "... (5000000 bytes)");
}

}  // namespace
}  // namespace eyehand::model
