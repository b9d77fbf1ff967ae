#include "tools/protocols/hebbian_samples.h"

#include "rig/atomic_file.h"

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
  rig::write_file_atomic(file, text);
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

}  // namespace eyehand::protocols
