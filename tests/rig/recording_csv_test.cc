// A recording's CSV rows are parsed whole: a cell that is not entirely a number, a
// value that is not finite, or a tick that does not increase is an error naming the
// file and the line, never a silent replay that does not end.
#include "tests/rig/backend_cases.h"

#include "rig/recording.h"

#include <fstream>
#include <sstream>

namespace eyehand::rig::testing {
namespace {

std::vector<std::string> read_lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

void write_lines(const std::filesystem::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file, std::ios::trunc);
  for (const auto& l : lines) out << l << '\n';
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();  // an empty last cell (the message)
  return out;
}

std::string join(const std::vector<std::string>& cells) {
  std::string out;
  for (const auto& c : cells) out += (out.empty() ? "" : ",") + c;
  return out;
}

// A copy of the shared mock recording whose `file` has cell `column` of data row
// `row` (1-based, after the header) replaced by `value`; returns the reader's error.
std::string error_after_edit(const std::string& file, int row, std::size_t column, const std::string& value) {
  TempDir tmp("csv_edit");
  const auto dir = tmp.path() / "rec";
  std::filesystem::copy(mock_recording(), dir, std::filesystem::copy_options::recursive);
  auto lines = read_lines(dir / file);
  auto cells = cells_of(lines.at(static_cast<std::size_t>(row)));
  cells.at(column) = value;
  lines[static_cast<std::size_t>(row)] = join(cells);
  write_lines(dir / file, lines);
  try {
    RecordingReader reader(dir);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    const std::string where = (dir / file).string() + ":" + std::to_string(row + 1) + ": ";
    EXPECT_NE(what.find(where), std::string::npos) << "names file and line: " << what;
    return what;
  }
  return "accepted";
}

TEST(RecordingCsv, TheUneditedRecordingReads) {
  RecordingReader reader(mock_recording());
  EXPECT_EQ(reader.group("arm").size(), 41u);
}

TEST(RecordingCsv, TrailingGarbageInANumberIsAnError) {
  const auto e = error_after_edit("joints_arm.csv", 3, 7, "1.5garbage");
  EXPECT_NE(e.find("position: expected a number, got '1.5garbage'"), std::string::npos) << e;
}

TEST(RecordingCsv, NonFiniteValuesAreErrors) {
  for (const char* bad : {"nan", "inf", "-inf"}) {
    const auto e = error_after_edit("joints_arm.csv", 2, 8, bad);
    EXPECT_NE(e.find("expected a finite number"), std::string::npos) << bad << ": " << e;
  }
}

TEST(RecordingCsv, ANegativeOrMalformedTickIsAnError) {
  EXPECT_NE(error_after_edit("joints_arm.csv", 4, 1, "-1").find("tick: expected a non-negative integer, got '-1'"),
            std::string::npos);
  EXPECT_NE(error_after_edit("frames.csv", 4, 1, "").find("tick: expected"), std::string::npos);
  EXPECT_NE(error_after_edit("frames.csv", 4, 1, " 3").find("tick: expected"), std::string::npos);
  EXPECT_NE(error_after_edit("frames.csv", 4, 2, "12x").find("time_ns: expected an integer"), std::string::npos);
}

TEST(RecordingCsv, TicksMustIncreaseStrictly) {
  const auto repeated = error_after_edit("frames.csv", 5, 1, "3");  // row 4 holds tick 3
  EXPECT_NE(repeated.find("ticks must increase strictly"), std::string::npos) << repeated;
  const auto back = error_after_edit("joints_arm.csv", 6, 1, "0");
  EXPECT_NE(back.find("tick: 0 after tick 4"), std::string::npos) << back;
}

}  // namespace
}  // namespace eyehand::rig::testing
