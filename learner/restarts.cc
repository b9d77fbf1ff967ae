#include "learner/restarts.h"

#include "learner/config_check.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace eyehand::learner {

void RestartConfig::validate() const { ConfigCheck("RestartConfig").at_least("restarts", restarts, 1); }

std::uint64_t restart_seed(std::uint64_t base_seed, int index) {
  std::uint64_t z = base_seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

RestartResult train_with_restarts(const RegressorFactory& factory, const Eigen::MatrixXd& inputs,
                                  const Eigen::MatrixXd& targets, const RestartConfig& config,
                                  const TrainingScore& score, const RestartObserver& observer) {
  config.validate();
  if (!factory) throw std::invalid_argument("train_with_restarts: empty factory");
  RestartResult result;
  RestartSummary& s = result.summary;
  double best = std::numeric_limits<double>::infinity();
  double sum = 0;
  int finite = 0;
  for (int i = 0; i < config.restarts; ++i) {
    const std::uint64_t seed = restart_seed(config.base_seed, i);
    std::unique_ptr<Regressor> model = factory(seed);
    model->fit(inputs, targets);
    double value = score ? score(*model, inputs, targets) : rms_error(model->predict(inputs), targets);
    if (!std::isfinite(value)) {
      value = std::numeric_limits<double>::infinity();
      ++s.non_finite;
    } else {
      sum += value;
      if (finite == 0 || value < s.min) s.min = value;
      if (finite == 0 || value > s.max) s.max = value;
      ++finite;
    }
    s.seeds.push_back(seed);
    s.training_scores.push_back(value);
    if (observer) observer(i, seed, *model, value);
    if (value < best) {
      best = value;
      s.best_index = i;
      result.best = std::move(model);
    }
  }
  if (finite == 0)
    throw std::runtime_error("train_with_restarts: no restart gave a finite training score (" +
                             std::to_string(config.restarts) + " restarts)");
  s.mean = sum / finite;
  double squares = 0;
  for (double v : s.training_scores)
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  s.variance = finite > 1 ? squares / (finite - 1) : 0.0;
  return result;
}

}  // namespace eyehand::learner
