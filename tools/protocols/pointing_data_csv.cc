// samples.csv and manifest.json of a pointing data set: the columns, the writer and the
// reader (tools/protocols/pointing_data.h).
#include "model/number_text.h"
#include "tools/protocols/pointing_data.h"

#include "tools/protocols/hebbian_samples.h"  // write_file_atomically

#include <cmath>
#include <cstdlib>
#include <fstream>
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
      c.emplace_back("q" + std::to_string(j), "teacher's IK angle of arm_joint_" + std::to_string(j) + " (rad)");
    for (int j = 1; j <= kPointingArmJoints; ++j)
      c.emplace_back("qm" + std::to_string(j), "measured angle of arm_joint_" + std::to_string(j) + " after driving (rad)");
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

void write_pointing_data(const std::filesystem::path& dir, const PointingDataset& d, nlohmann::ordered_json manifest) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  const auto& columns = pointing_csv_columns();
  for (std::size_t c = 0; c < columns.size(); ++c) csv << (c ? "," : "") << columns[c].first;
  csv << "\n";
  for (int n = 0; n < d.size(); ++n) {
    std::vector<double> row{double(n), double(d.test[n])};
    auto add = [&](const auto& m) {
      for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(n, c));
    };
    add(d.pixels);
    add(d.ball_true);
    add(d.ball_triangulated);
    add(d.head_joints);
    add(d.fixation);
    add(d.joints);
    add(d.joints_measured);
    add(d.hand);
    add(d.hand_fk);
    row.push_back(d.ik_error[n]);
    row.push_back(d.drive_ticks[n]);
    row.push_back(d.stamp_s[n]);
    for (std::size_t c = 0; c < row.size(); ++c) csv << (c ? "," : "") << exact_number(row[c]);
    csv << "\n";
  }
  write_file_atomically(dir / "samples.csv", csv.str());

  manifest["samples"] = d.size();
  manifest["train_samples"] = d.train_rows().size();
  manifest["test_samples"] = d.test_rows().size();
  manifest["collection"] = d.info;
  nlohmann::ordered_json cols = nlohmann::ordered_json::object();
  for (const auto& [name, meaning] : columns) cols[name] = meaning;
  manifest["columns"] = cols;
  manifest.erase("complete");
  manifest["complete"] = true;
  write_file_atomically(dir / "manifest.json", manifest.dump(2) + "\n");
}

PointingDataset read_pointing_data(const std::filesystem::path& dir) {
  const std::filesystem::path manifest_file = dir / "manifest.json", csv_file = dir / "samples.csv";
  std::ifstream mf(manifest_file);
  if (!mf) throw std::runtime_error(manifest_file.string() + ": cannot be read (no pointing data set here)");
  nlohmann::ordered_json manifest;
  try {
    manifest = nlohmann::ordered_json::parse(mf);
  } catch (const std::exception& e) {
    throw std::runtime_error(manifest_file.string() + ": not valid JSON: " + e.what());
  }
  if (!manifest.contains("complete") || manifest["complete"] != true)
    throw std::runtime_error(manifest_file.string() + ": the data set is not complete (\"complete\": true missing)");
  std::ifstream in(csv_file);
  if (!in) throw std::runtime_error(csv_file.string() + ": cannot be read");
  const auto& columns = pointing_csv_columns();
  std::string line;
  std::getline(in, line);
  std::string expected;
  for (std::size_t c = 0; c < columns.size(); ++c) expected += (c ? "," : "") + columns[c].first;
  if (line != expected) throw std::runtime_error(csv_file.string() + ":1: header is not the pointing data set's: " + line);
  std::vector<std::vector<double>> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      // Only the true ball may be unknown (presented balls).
      const bool may_be_nan = row.size() >= 6 && row.size() <= 8;
      if (cell.empty() || end != cell.c_str() + cell.size() || !(std::isfinite(v) || (may_be_nan && std::isnan(v))))
        throw std::runtime_error(csv_file.string() + ":" + std::to_string(line_no) + ": column " +
                                 columns[std::min(row.size(), columns.size() - 1)].first + ": '" + cell +
                                 "' is not a finite number" + (may_be_nan ? " or nan" : ""));
      row.push_back(v);
    }
    if (row.size() != columns.size())
      throw std::runtime_error(csv_file.string() + ":" + std::to_string(line_no) + ": " + std::to_string(row.size()) +
                               " values, expected " + std::to_string(columns.size()));
    rows.push_back(std::move(row));
  }
  PointingDataset d;
  d.resize(static_cast<int>(rows.size()));
  for (int n = 0; n < d.size(); ++n) {
    const auto& r = rows[n];
    std::size_t c = 1;
    d.test[n] = r[c++] != 0;
    auto take = [&](Eigen::MatrixXd& m) {
      for (Eigen::Index k = 0; k < m.cols(); ++k) m(n, k) = r[c++];
    };
    take(d.pixels);
    take(d.ball_true);
    take(d.ball_triangulated);
    take(d.head_joints);
    take(d.fixation);
    take(d.joints);
    take(d.joints_measured);
    take(d.hand);
    take(d.hand_fk);
    d.ik_error[n] = r[c++];
    d.drive_ticks[n] = r[c++];
    d.stamp_s[n] = r[c++];
  }
  if (manifest.contains("collection")) d.info = manifest["collection"];
  d.info["source_dir"] = dir.string();
  return d;
}

}  // namespace eyehand::protocols
