#include "learner/hebbian_sweep.h"

#include "model/core/parallel_for.h"
#include "model/core/thread_budget.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace eyehand::learner {

namespace {

void check_list(const std::vector<double>& v, const char* field, bool allow_zero) {
  if (v.empty()) throw std::invalid_argument(std::string("SweepOptions.grid.") + field + " is empty");
  for (double x : v)
    if (!std::isfinite(x) || x < 0.0 || (!allow_zero && x == 0.0))
      throw std::invalid_argument(std::string("SweepOptions.grid.") + field + " has a bad value " + std::to_string(x));
}

Eigen::MatrixXd take_rows(const Eigen::MatrixXd& m, const std::vector<Eigen::Index>& rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (std::size_t r = 0; r < rows.size(); ++r) out.row(static_cast<Eigen::Index>(r)) = m.row(rows[r]);
  return out;
}

}  // namespace

void SweepOptions::validate() const {
  check_list(grid.sigma, "sigma", false);
  check_list(grid.eta, "eta", false);
  check_list(grid.training_weight, "training_weight", true);
  if (folds < 2) throw std::invalid_argument("SweepOptions.folds = " + std::to_string(folds) + ": must be >= 2");
  if (block_length < 1)
    throw std::invalid_argument("SweepOptions.block_length = " + std::to_string(block_length) + ": must be >= 1");
  if (threads < 0) throw std::invalid_argument("SweepOptions.threads = " + std::to_string(threads) + ": must be >= 0");
}

SweepResult sweep_hebbian(const HebbianConfig& base, const Eigen::MatrixXd& sensory_raw,
                          const Eigen::MatrixXd& motor_raw, const SweepOptions& options,
                          const std::optional<LinearScaler>& motor_scaler,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  base.validate();
  options.validate();
  if (sensory_raw.rows() != motor_raw.rows())
    throw std::invalid_argument("sweep_hebbian: " + std::to_string(sensory_raw.rows()) + " sensory samples but " +
                                std::to_string(motor_raw.rows()) + " motor samples");
  const Eigen::Index n = sensory_raw.rows();
  const Eigen::Index blocks = (n + options.block_length - 1) / options.block_length;
  if (blocks < 2 * options.folds)
    throw std::invalid_argument("sweep_hebbian: " + std::to_string(n) + " samples make " + std::to_string(blocks) +
                                " blocks of " + std::to_string(options.block_length) + ", fewer than 2 per fold");

  // Balanced random assignment of blocks to folds.
  std::vector<int> block_fold(blocks);
  for (Eigen::Index b = 0; b < blocks; ++b) block_fold[b] = static_cast<int>(b % options.folds);
  std::mt19937_64 rng(options.seed);
  std::shuffle(block_fold.begin(), block_fold.end(), rng);
  std::vector<std::vector<Eigen::Index>> train_rows(options.folds), valid_rows(options.folds);
  for (Eigen::Index r = 0; r < n; ++r) {
    const int f = block_fold[r / options.block_length];
    for (int g = 0; g < options.folds; ++g) (g == f ? valid_rows : train_rows)[g].push_back(r);
  }

  // Normalised error is relative to the whole training set's motor range, the same for every fold.
  const LinearScaler full_motor = motor_scaler ? *motor_scaler : LinearScaler::fit(motor_raw);
  const Eigen::Index outputs = motor_raw.cols();
  std::vector<Eigen::MatrixXd> s_train(options.folds), m_train(options.folds), s_valid(options.folds),
      m_valid(options.folds);
  for (int f = 0; f < options.folds; ++f) {
    s_train[f] = take_rows(sensory_raw, train_rows[f]);
    m_train[f] = take_rows(motor_raw, train_rows[f]);
    s_valid[f] = take_rows(sensory_raw, valid_rows[f]);
    m_valid[f] = take_rows(motor_raw, valid_rows[f]);
  }

  const auto& g = options.grid;
  std::vector<SweepRow> rows;
  for (double sigma : g.sigma)
    for (double eta : g.eta)
      for (double c : g.training_weight) {
        SweepRow row;
        row.sigma = sigma;
        row.eta = eta;
        row.training_weight = c;
        rows.push_back(row);
      }
  const std::size_t total = rows.size() * static_cast<std::size_t>(options.folds);
  std::mutex progress_mutex;
  std::size_t done = 0;

  // One grid point: its networks on every fold, scored on the held-out folds. Points are
  // independent and each is computed alone, so the result does not depend on the threads.
  auto score = [&](SweepRow& row) {
    HebbianConfig config = base;
    config.sigma = row.sigma;
    config.eta = row.eta;
    config.training_weight = row.training_weight;
    config.validate();
    Eigen::VectorXd squared = Eigen::VectorXd::Zero(outputs);
    Eigen::Index count = 0;
    for (int f = 0; f < options.folds; ++f) {
      const HebbianNetwork net = fit_hebbian(config, s_train[f], m_train[f], motor_scaler);
      const Eigen::MatrixXd error = net.predict_rows(s_valid[f]) - m_valid[f];
      squared += error.array().square().colwise().sum().matrix().transpose();
      count += error.rows();
      if (progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++done, total);
      }
    }
    for (Eigen::Index o = 0; o < outputs; ++o) {
      const double rmse = std::sqrt(squared[o] / static_cast<double>(count));
      row.rmse_raw.push_back(rmse);
      const double range = full_motor.in_max()[o] - full_motor.in_min()[o];
      row.rmse_normalised.push_back(range > 0 ? rmse / range : rmse);
    }
    row.score = std::accumulate(row.rmse_normalised.begin(), row.rmse_normalised.end(), 0.0) /
                static_cast<double>(outputs);
  };

  // Workers take the next grid point in turn; the first failure (in grid order) is rethrown.
  // A worker of a sweep runs on its share of the cores (model/core/thread_budget.h).
  const int budget = options.threads > 0 ? options.threads : thread_budget();
  parallel_for(rows.size(), static_cast<std::size_t>(budget), [&](std::size_t i) { score(rows[i]); });

  SweepResult result;
  result.rows = std::move(rows);
  for (std::size_t i = 1; i < result.rows.size(); ++i)
    if (result.rows[i].score < result.rows[result.best].score) result.best = i;
  result.best_config = base;
  result.best_config.sigma = result.rows[result.best].sigma;
  result.best_config.eta = result.rows[result.best].eta;
  result.best_config.training_weight = result.rows[result.best].training_weight;
  return result;
}

}  // namespace eyehand::learner
