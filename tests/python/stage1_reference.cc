// The C++ side of the Python stage-1 comparison: trains the Hebbian network with the
// library's defaults on a CSV sample set and prints the test RMSE per joint (rad), with
// every digit, then the predicted joints of every test row, for Python to compare with
// its own run through the bindings.
// CSV rows: pan, tilt, vergence (rad), joint0, joint1 (rad); no header.
// Usage: stage1_reference TRAIN_CSV TEST_CSV SEED
#include "learner/hebbian_network.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

Eigen::MatrixXd read_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  std::vector<std::vector<double>> rows;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    if (row.size() != 5) throw std::runtime_error(file + ":" + std::to_string(n) + ": expected 5 values");
    rows.push_back(row);
  }
  Eigen::MatrixXd m(rows.size(), 5);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int j = 0; j < 5; ++j) m(Eigen::Index(i), j) = rows[i][std::size_t(j)];
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: stage1_reference TRAIN_CSV TEST_CSV SEED\n");
    return 2;
  }
  try {
    const Eigen::MatrixXd train = read_csv(argv[1]), test = read_csv(argv[2]);
    eyehand::learner::HebbianConfig config;
    config.seed = std::stoull(argv[3]);
    eyehand::learner::HebbianNetwork net(
        eyehand::learner::NetworkShape::fit(config, train.leftCols(3), train.rightCols(2)));
    net.train(train.leftCols(3), train.rightCols(2));
    const Eigen::MatrixXd predicted = net.predict_rows(test.leftCols(3));
    const Eigen::MatrixXd error = predicted - test.rightCols(2);
    for (int j = 0; j < 2; ++j) std::printf("%.17g ", std::sqrt(error.col(j).squaredNorm() / double(error.rows())));
    std::printf("\n");
    for (Eigen::Index i = 0; i < predicted.rows(); ++i) std::printf("%.17g %.17g\n", predicted(i, 0), predicted(i, 1));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stage1_reference: %s\n", e.what());
    return 1;
  }
  return 0;
}
