// samples.csv of a pointing data set as a table (tools/protocols/pointing_table.h).
#include "tools/protocols/pointing_table.h"

#include "model/core/number_text.h"
#include "tools/protocols/pointing_teacher.h"  // kPointingArmJoints

#include "model/input_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace eyehand::protocols {

const std::vector<std::pair<std::string, std::string>>& pointing_csv_columns() {
  static const std::vector<std::pair<std::string, std::string>> columns = [] {
    std::vector<std::pair<std::string, std::string>> c{
        {"index", "sample number in collection order"},
        {"test", "1: test sample, 0: training sample"},
        {"i_L", "ball u in the left image (px, 0 = centre of the first pixel, right)"},
        {"j_L", "ball v in the left image (px, down)"},
        {"i_R", "ball u in the right image (px)"},
        {"j_R", "ball v in the right image (px)"},
        {"ball_x", "true ball position, where it was placed (world, m); nan: presented, not known"},
        {"ball_y", "true ball position (world, m)"},
        {"ball_z", "true ball position (world, m)"},
        {"tri_x", "triangulated ball position, the teacher's estimate (world, m)"},
        {"tri_y", "triangulated ball position (world, m)"},
        {"tri_z", "triangulated ball position (world, m)"},
        {"head_pan", "measured head pan held during the sample (rad)"},
        {"head_tilt", "measured head tilt held during the sample (rad)"},
        {"fix_pan", "pan that would fixate the triangulated ball (rad)"},
        {"fix_tilt", "tilt that would fixate the triangulated ball (rad)"},
        {"fix_vergence", "vergence 2 atan(B / 2 r) at the triangulated ball's range r (rad)"}};
    for (int j = 1; j <= kPointingArmJoints; ++j)
      c.emplace_back("q" + std::to_string(j), "teacher's IK angle of pointing joint " + std::to_string(j) + " (experiments.pointing.joints, rad)");
    for (int j = 1; j <= kPointingArmJoints; ++j)
      c.emplace_back("qm" + std::to_string(j), "measured angle of pointing joint " + std::to_string(j) + " after driving (rad)");
    for (const char* a : {"x", "y", "z"})
      c.emplace_back(std::string("hand_") + a, "hand LED after driving (world, m): rig ground truth, or the forward kinematics of qm1..qm7 for presented balls");
    for (const char* a : {"x", "y", "z"})
      c.emplace_back(std::string("hand_fk_") + a, "forward kinematics of q1..q7 (world, m)");
    c.emplace_back("ik_error", "|triangulated ball - IK hand| (m): the ball's distance beyond reach");
    c.emplace_back("drive_ticks", "control ticks the arm took to settle at q1..q7");
    c.emplace_back("stamp_s", "frame time of the stereo pair (s)");
    return c;
  }();
  return columns;
}

PointingTable parse_pointing_table(const std::string& manifest_text, const std::string& csv_text,
                                  const std::string& manifest_label, const std::string& csv_label) {
  const nlohmann::ordered_json manifest = nlohmann::ordered_json::parse(manifest_text, nullptr, false);
  if (manifest.is_discarded()) throw std::runtime_error(manifest_label + ": not valid JSON");
  if (!manifest.is_object() || !manifest.contains("complete") || manifest["complete"] != true)
    throw std::runtime_error(manifest_label + ": the data set is not complete (\"complete\": true missing)");
  // A file cut at a row boundary parses; the manifest's count is what tells it is short.
  const auto count = [&](const char* key) -> long long {
    if (!manifest.contains(key) || !manifest[key].is_number_unsigned())
      throw std::runtime_error(manifest_label + ": " + key + " is missing or not a count");
    return manifest[key].get<long long>();
  };
  const long long samples = count("samples"), train = count("train_samples"), test = count("test_samples");
  std::istringstream in(csv_text);
  const auto& columns = pointing_csv_columns();
  std::string line;
  std::getline(in, line);
  std::string expected;
  for (std::size_t c = 0; c < columns.size(); ++c) expected += (c ? "," : "") + columns[c].first;
  if (line != expected)
    throw std::runtime_error(csv_label + ":1: header is not the pointing data set's: " + model::quote_for_message(line));
  std::vector<std::vector<double>> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      if (row.size() == columns.size()) break;  // too many: reported below
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      // Only the true ball may be unknown (presented balls).
      const bool may_be_nan = row.size() >= 6 && row.size() <= 8;
      if (cell.empty() || end != cell.c_str() + cell.size() || !(std::isfinite(v) || (may_be_nan && std::isnan(v))))
        throw std::runtime_error(csv_label + ":" + std::to_string(line_no) + ": column " + columns[row.size()].first +
                                 ": '" + model::quote_for_message(cell) + "' is not a finite number" +
                                 (may_be_nan ? " or nan" : ""));
      row.push_back(v);
    }
    if (row.size() != columns.size() || !ss.eof())
      throw std::runtime_error(csv_label + ":" + std::to_string(line_no) + ": " + (ss.eof() ? std::to_string(row.size()) : "more") +
                               " values, expected " + std::to_string(columns.size()));
    if (row[0] != static_cast<double>(rows.size()))
      throw std::runtime_error(csv_label + ":" + std::to_string(line_no) + ": index " + exact_number(row[0]) + ", expected " +
                               std::to_string(rows.size()) + " (samples in collection order)");
    if (row[1] != 0 && row[1] != 1)
      throw std::runtime_error(csv_label + ":" + std::to_string(line_no) + ": test " + exact_number(row[1]) + ", expected 0 or 1");
    rows.push_back(std::move(row));
    if (static_cast<long long>(rows.size()) > samples) break;  // reported below
  }
  long long test_rows = 0;
  for (const auto& r : rows) test_rows += r[1] != 0;
  const long long n_rows = static_cast<long long>(rows.size());
  if (n_rows != samples || test_rows != test || n_rows - test_rows != train)
    throw std::runtime_error(csv_label + ": " + std::to_string(n_rows) + " samples (" + std::to_string(n_rows - test_rows) +
                             " train, " + std::to_string(test_rows) + " test), the manifest says " + std::to_string(samples) +
                             " (" + std::to_string(train) + " train, " + std::to_string(test) +
                             " test): the file was cut or mixed with another");
  PointingTable table;
  table.rows = std::move(rows);
  if (manifest.contains("collection")) table.collection = manifest["collection"];
  return table;
}

}  // namespace eyehand::protocols
