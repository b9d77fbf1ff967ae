#include "tools/protocols/hebbian_samples.h"

#include "model/core/atomic_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace eyehand::protocols {

void SampleSet::reserve(int n) {
  sensory.resize(n, 3);
  motor.resize(n, 2);
  stamp_s.clear();
  group.clear();
  stamp_s.reserve(n);
  group.reserve(n);
}

void SampleSet::add(const Eigen::Vector3d& s, const Eigen::Vector2d& m, double stamp, int group_index) {
  const int row = static_cast<int>(stamp_s.size());
  if (row >= sensory.rows()) {
    sensory.conservativeResize(std::max<Eigen::Index>(16, 2 * sensory.rows()), 3);
    motor.conservativeResize(sensory.rows(), 2);
  }
  sensory.row(row) = s.transpose();
  motor.row(row) = m.transpose();
  stamp_s.push_back(stamp);
  group.push_back(group_index);
}

void SampleSet::shrink() {
  const Eigen::Index n = static_cast<Eigen::Index>(stamp_s.size());
  sensory.conservativeResize(n, 3);
  motor.conservativeResize(n, 2);
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  eyehand::write_file_atomic(file, text);
}

void write_samples_csv(const std::filesystem::path& file, const SampleSet& samples,
                       const Eigen::MatrixXd* sensory01, const Eigen::MatrixXd* motor01) {
  std::ostringstream out;
  out.precision(17);
  out << "stamp_s,group";
  for (const auto& n : samples.sensory_names) out << ',' << n;
  for (const auto& n : samples.motor_names) out << ',' << n;
  if (sensory01)
    for (const auto& n : samples.sensory_names) out << ',' << n << "_01";
  if (motor01)
    for (const auto& n : samples.motor_names) out << ',' << n << "_01";
  out << '\n';
  for (int r = 0; r < samples.size(); ++r) {
    out << samples.stamp_s[r] << ',' << samples.group[r];
    for (Eigen::Index c = 0; c < samples.sensory.cols(); ++c) out << ',' << samples.sensory(r, c);
    for (Eigen::Index c = 0; c < samples.motor.cols(); ++c) out << ',' << samples.motor(r, c);
    if (sensory01)
      for (Eigen::Index c = 0; c < sensory01->cols(); ++c) out << ',' << (*sensory01)(r, c);
    if (motor01)
      for (Eigen::Index c = 0; c < motor01->cols(); ++c) out << ',' << (*motor01)(r, c);
    out << '\n';
  }
  write_file_atomically(file, out.str());
}

SampleSet read_samples_csv(const std::filesystem::path& file, int sensory_columns, int motor_columns) {
  const std::string name = file.string();
  auto fail = [&](const std::string& why) -> std::runtime_error { return std::runtime_error(name + ": " + why); };
  if (!std::filesystem::is_regular_file(file)) throw fail("no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw fail("cannot be read");
  auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
  };
  std::string line;
  if (!std::getline(in, line)) throw fail("is empty (expected a header stamp_s,group,...)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split(line);
  const std::size_t needed = 2 + static_cast<std::size_t>(sensory_columns + motor_columns);
  if (header.size() < needed || header[0] != "stamp_s" || header[1] != "group")
    throw fail("header '" + line + "' is not stamp_s,group followed by " + std::to_string(sensory_columns) +
               " sensory and " + std::to_string(motor_columns) + " motor columns");
  SampleSet samples;
  samples.sensory_names.assign(header.begin() + 2, header.begin() + 2 + sensory_columns);
  samples.motor_names.assign(header.begin() + 2 + sensory_columns, header.begin() + static_cast<long>(needed));
  std::vector<std::vector<double>> rows;
  for (long number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() < needed)
      throw fail("line " + std::to_string(number) + " has " + std::to_string(fields.size()) + " fields, expected " +
                 std::to_string(header.size()));
    std::vector<double> row(needed);
    for (std::size_t c = 0; c < needed; ++c) {
      // from_chars, not strtod: a comma-decimal locale must not change what is read.
      const std::string& f = fields[c];
      double v = std::nan("");
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v))
        throw fail("line " + std::to_string(number) + ", column " + header[c] + ": '" + fields[c] +
                   "' is not a finite number");
      row[c] = v;
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw fail("has a header but no samples");
  const int n = static_cast<int>(rows.size());
  samples.sensory.resize(n, sensory_columns);
  samples.motor.resize(n, motor_columns);
  for (int r = 0; r < n; ++r) {
    samples.stamp_s.push_back(rows[r][0]);
    samples.group.push_back(static_cast<int>(rows[r][1]));
    for (int c = 0; c < sensory_columns; ++c) samples.sensory(r, c) = rows[r][2 + c];
    for (int c = 0; c < motor_columns; ++c) samples.motor(r, c) = rows[r][2 + sensory_columns + c];
  }
  return samples;
}

}  // namespace eyehand::protocols
