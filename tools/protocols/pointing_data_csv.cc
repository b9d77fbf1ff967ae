// samples.csv and manifest.json of a pointing data set: the columns, the writer and the
// reader (tools/protocols/pointing_data.h).
#include "model/core/number_text.h"
#include "tools/protocols/pointing_data.h"

#include "tools/protocols/hebbian_samples.h"  // write_file_atomically

#include "model/input_file.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace eyehand::protocols {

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
  std::error_code ec;
  if (!std::filesystem::exists(manifest_file, ec))
    throw std::runtime_error(manifest_file.string() + ": cannot be read (no pointing data set here)");
  const std::string manifest_text = model::read_input_file(manifest_file, model::InputKind::kManifest);
  const std::string csv_text = model::read_input_file(csv_file, model::InputKind::kCsv);
  PointingDataset d = parse_pointing_data(manifest_text, csv_text, manifest_file.string(), csv_file.string());
  d.info["source_dir"] = dir.string();
  return d;
}

PointingDataset parse_pointing_data(const std::string& manifest_text, const std::string& csv_text,
                                    const std::string& manifest_label, const std::string& csv_label) {
  const PointingTable table = parse_pointing_table(manifest_text, csv_text, manifest_label, csv_label);
  const auto& rows = table.rows;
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
  if (!table.collection.is_null()) d.info = table.collection;
  return d;
}

}  // namespace eyehand::protocols
