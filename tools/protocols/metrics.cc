#include "tools/protocols/metrics.h"

#include <Eigen/QR>

#include <map>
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

namespace {
// Squared residuals of the least-squares affine fit, per column summed over rows.
Eigen::VectorXd affine_residual_sq(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
  Eigen::MatrixXd design(x.rows(), x.cols() + 1);
  design << x, Eigen::VectorXd::Ones(x.rows());
  const Eigen::MatrixXd w = design.colPivHouseholderQr().solve(y);
  return (design * w - y).colwise().squaredNorm().transpose();
}
}  // namespace

AffineFitResidual affine_fit_residual(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs,
                                      const std::vector<int>& groups) {
  if (inputs.rows() != outputs.rows() || inputs.rows() <= inputs.cols())
    throw std::invalid_argument("affine_fit_residual: need more rows than inputs, and as many input as output rows");
  AffineFitResidual r;
  const double n = static_cast<double>(inputs.rows());
  r.global = (affine_residual_sq(inputs, outputs) / n).cwiseSqrt();
  if (groups.empty()) return r;
  if (static_cast<Eigen::Index>(groups.size()) != inputs.rows())
    throw std::invalid_argument("affine_fit_residual: one group per row");
  std::map<int, std::vector<Eigen::Index>> rows_of;
  for (Eigen::Index i = 0; i < inputs.rows(); ++i) rows_of[groups[i]].push_back(i);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(outputs.cols());
  double counted = 0;
  for (const auto& [group, rows] : rows_of) {
    if (static_cast<Eigen::Index>(rows.size()) <= inputs.cols() + 1) continue;  // too few to fit
    sum += affine_residual_sq(inputs(rows, Eigen::all), outputs(rows, Eigen::all));
    counted += static_cast<double>(rows.size());
  }
  r.per_group = counted > 0 ? Eigen::VectorXd((sum / counted).cwiseSqrt()) : Eigen::VectorXd();
  return r;
}

}  // namespace eyehand::protocols
