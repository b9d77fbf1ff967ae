#include "tools/protocols/metrics.h"

#include <stdexcept>
#include <string>

namespace eyehand::protocols {
namespace {
void check_same_shape(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.rows() == 0)
    throw std::invalid_argument(std::string(what) + ": shapes " + std::to_string(a.rows()) + "x" +
                                std::to_string(a.cols()) + " and " + std::to_string(b.rows()) + "x" +
                                std::to_string(b.cols()) + " differ or are empty");
}
}  // namespace

Eigen::VectorXd rmse(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual) {
  check_same_shape(predicted, actual, "rmse");
  return ((predicted - actual).array().square().colwise().sum() / static_cast<double>(actual.rows()))
      .sqrt()
      .transpose();
}

Eigen::VectorXd wrong_direction_ratio(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual,
                                      double threshold) {
  check_same_shape(predicted, actual, "wrong_direction_ratio");
  Eigen::VectorXd ratio(actual.cols());
  for (Eigen::Index c = 0; c < actual.cols(); ++c) {
    Eigen::Index wrong = 0;
    for (Eigen::Index r = 0; r < actual.rows(); ++r)
      if (std::abs(actual(r, c)) > threshold && predicted(r, c) * actual(r, c) < 0) ++wrong;
    ratio[c] = static_cast<double>(wrong) / static_cast<double>(actual.rows());
  }
  return ratio;
}

MeanVar mean_var(const Eigen::VectorXd& values) {
  if (values.size() == 0) throw std::invalid_argument("mean_var: no values");
  MeanVar mv;
  mv.mean = values.mean();
  mv.var = (values.array() - mv.mean).square().mean();
  return mv;
}

Eigen::VectorXd row_distances(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  check_same_shape(a, b, "row_distances");
  return (a - b).rowwise().norm();
}

}  // namespace eyehand::protocols
