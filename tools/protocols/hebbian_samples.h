// Samples collected by the first paper's protocols: what the networks learn from and are
// tested on. Raw units: rad for joints and head angles, px for image differences.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::protocols {

struct SampleSet {
  std::vector<std::string> sensory_names;  // e.g. pan, tilt, vergence
  std::vector<std::string> motor_names;    // e.g. joint0, joint1
  Eigen::MatrixXd sensory;                 // rows = samples
  Eigen::MatrixXd motor;                   // rows = samples
  std::vector<double> stamp_s;             // frame time of each sample
  std::vector<int> group;                  // stage 2: the origin a sample belongs to; else 0
  std::vector<Eigen::Vector2d> origins;    // stage 2: origins[g], the measured joints (rad) at origin g

  int size() const { return static_cast<int>(stamp_s.size()); }
  void reserve(int n);
  void add(const Eigen::Vector3d& s, const Eigen::Vector2d& m, double stamp, int group_index = 0);
  void shrink();  // drops the unused reserved rows
};

// Writes the samples as CSV (one row a sample: stamp, group, raw sensory, raw motor, and
// when `sensory01`/`motor01` are given, the normalised values too), via a temporary file
// and a rename. Throws std::runtime_error naming the file on an I/O error.
void write_samples_csv(const std::filesystem::path& file, const SampleSet& samples,
                       const Eigen::MatrixXd* sensory01 = nullptr, const Eigen::MatrixXd* motor01 = nullptr);

// Reads a file write_samples_csv wrote (raw columns only): the header is stamp_s, group, then
// `sensory_columns` sensory and `motor_columns` motor names; any further columns (the
// normalised ones) are ignored. Throws std::runtime_error naming the file (and the line) when
// it is missing or unreadable, the header is not such a header, a field is not a finite
// number, a row is short, or there are no rows.
SampleSet read_samples_csv(const std::filesystem::path& file, int sensory_columns = 3, int motor_columns = 2);

// Writes `text` to `file` through a temporary file and a rename, so that a reader never
// sees half a file. Throws std::runtime_error naming the file.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace eyehand::protocols
