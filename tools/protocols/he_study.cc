#include "tools/protocols/he_study.h"

#include "tools/protocols/hebbian_experiment.h"
#include "tools/protocols/progress.h"
#include "model/core/units.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace eyehand::protocols {
namespace fs = std::filesystem;

namespace {

void he_require_column(const SampleSet& samples, int column, const char* what) {
  if (column < 0 || column >= samples.sensory.cols())
    throw std::invalid_argument(std::string(what) + ": sensory column " + std::to_string(column) + " of " +
                                std::to_string(samples.sensory.cols()));
}

// The rows `rows` of `samples`, in that order.
SampleSet he_select_rows(const SampleSet& samples, const std::vector<int>& rows) {
  SampleSet out;
  out.sensory_names = samples.sensory_names;
  out.motor_names = samples.motor_names;
  out.sensory.resize(static_cast<Eigen::Index>(rows.size()), samples.sensory.cols());
  out.motor.resize(static_cast<Eigen::Index>(rows.size()), samples.motor.cols());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out.sensory.row(r) = samples.sensory.row(rows[r]);
    out.motor.row(r) = samples.motor.row(rows[r]);
    out.stamp_s.push_back(samples.stamp_s[rows[r]]);
    out.group.push_back(samples.group[rows[r]]);
  }
  return out;
}

std::string he_format(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

std::vector<double> he_degrees(const Eigen::VectorXd& v) {
  std::vector<double> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = v[i] * kDegPerRad;
  return out;
}

}  // namespace

StudySamples load_study_samples(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": no such folder (expected one written by eyehand reproduce)");
  const fs::path stage1 = dir / "stage1";
  StudySamples s;
  s.label = fs::absolute(dir).lexically_normal().filename().string();
  if (s.label.empty()) s.label = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  s.train = read_samples_csv(stage1 / "train_raw.csv");
  s.test = read_samples_csv(stage1 / "test_raw.csv");
  const fs::path as_read = stage1 / "train_as_read_raw.csv";
  if (fs::exists(as_read)) {
    s.train_as_read = read_samples_csv(as_read);
    if (s.train_as_read->size() != s.train.size())
      throw std::runtime_error(as_read.string() + ": " + std::to_string(s.train_as_read->size()) + " samples, but " +
                               (stage1 / "train_raw.csv").string() + " has " + std::to_string(s.train.size()));
  }
  return s;
}

std::vector<double> skew_weights(const SampleSet& samples, int column, double k) {
  he_require_column(samples, column, "skew_weights");
  if (samples.size() < 1) throw std::invalid_argument("skew_weights: no samples");
  if (!std::isfinite(k)) throw std::invalid_argument("skew_weights: k is not finite");
  const Eigen::VectorXd x = samples.sensory.col(column);
  const double lo = x.minCoeff(), hi = x.maxCoeff();
  if (!(hi > lo)) throw std::invalid_argument("skew_weights: sensory column " + std::to_string(column) + " has no spread");
  std::vector<double> w(x.size());
  double sum = 0;
  // exp(k (z - 1)) rather than exp(k z): the same ratios, and no overflow for a large k.
  for (Eigen::Index i = 0; i < x.size(); ++i) sum += w[i] = std::exp(k * ((x[i] - lo) / (hi - lo) - 1.0));
  for (double& v : w) v /= sum;
  return w;
}

std::vector<double> skew_weights_for(const SampleSet& reference, const SampleSet& target, int column, double k) {
  skew_weights(reference, column, k);  // the same checks
  he_require_column(target, column, "skew_weights_for");
  const double lo = reference.sensory.col(column).minCoeff(), hi = reference.sensory.col(column).maxCoeff();
  std::vector<double> w(target.sensory.rows());
  for (Eigen::Index i = 0; i < target.sensory.rows(); ++i)
    w[i] = std::exp(k * ((target.sensory(i, column) - lo) / (hi - lo) - 1.0));
  return w;
}

SampleSet skew_resample(const SampleSet& samples, int column, double k, int n, std::uint64_t seed) {
  if (n < 1) throw std::invalid_argument("skew_resample: n must be positive");
  const std::vector<double> w = skew_weights(samples, column, k);
  std::vector<double> cdf(w.size());
  std::partial_sum(w.begin(), w.end(), cdf.begin());
  std::mt19937_64 rng(seed);
  std::vector<int> rows(n);
  for (int& r : rows) {
    // 53 random bits to [0, 1): the same draws with any standard library.
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53 * cdf.back();
    r = static_cast<int>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
    r = std::min(r, static_cast<int>(w.size()) - 1);
  }
  std::sort(rows.begin(), rows.end());
  return he_select_rows(samples, rows);
}

SampleSet quantise(const SampleSet& samples, const std::vector<int>& columns, double step) {
  if (!(step > 0) || !std::isfinite(step)) throw std::invalid_argument("quantise: the step must be positive and finite");
  SampleSet out = samples;
  for (int c : columns) {
    he_require_column(samples, c, "quantise");
    for (Eigen::Index r = 0; r < out.sensory.rows(); ++r) out.sensory(r, c) = step * std::round(samples.sensory(r, c) / step);
  }
  return out;
}

HeStudyConfig HeStudyConfig::full() { return HeStudyConfig{}; }

HeStudyConfig HeStudyConfig::quick() {
  HeStudyConfig c;
  c.sweep_options.grid = HebbianExperimentConfig::quick().sweep_options.grid;
  c.skews = {0, 2, 6};
  c.neurons = {5, 10};
  c.quantisation_multiples = {1, 32};
  c.bootstrap_resamples = 500;
  return c;
}

void HeStudyConfig::validate() const {
  network.validate();
  sweep_options.validate();
  if (bootstrap_resamples < 10) throw std::invalid_argument("bootstrap_resamples must be at least 10");
  for (double k : skews)
    if (!std::isfinite(k)) throw std::invalid_argument("skews: a level is not finite");
  for (int n : neurons)
    if (n < 2 || n > 40) throw std::invalid_argument("neurons: " + std::to_string(n) + " is not in [2, 40]");
  for (int m : quantisation_multiples)
    if (m < 1) throw std::invalid_argument("quantisation_multiples: " + std::to_string(m) + " is not positive");
}

HeStudyCondition run_he_condition(const SampleSet& train, const SampleSet& test, const learner::HebbianConfig& network,
                                  bool sweep, const learner::SweepOptions& sweep_options, int bootstrap_resamples,
                                  std::uint64_t bootstrap_seed, const std::vector<double>& test_weights) {
  // The motor range is the training samples' joint range (the experiment uses its rig roles'
  // range, which these folders do not record), the same for both allocations and all folds.
  const learner::LinearScaler motor_range = learner::LinearScaler::fit(train.motor);
  AllocationResult he =
      train_allocation(train, network, learner::Allocation::histogram_equalised, sweep, sweep_options, motor_range);
  AllocationResult uniform = train_allocation(train, network, learner::Allocation::uniform, sweep, sweep_options, motor_range);
  evaluate_allocation(he, test, kWrongDirectionThresholdRad);
  evaluate_allocation(uniform, test, kWrongDirectionThresholdRad);
  HeStudyCondition c;
  c.train_samples = train.size();
  c.test_samples = test.size();
  c.he_rmse = he.rmse;
  c.uniform_rmse = uniform.rmse;
  c.difference = paired_bootstrap_rmse(he.predicted, uniform.predicted, test.motor, bootstrap_resamples, bootstrap_seed);
  if (!test_weights.empty()) {
    auto weighted_rmse = [&](const Eigen::MatrixXd& predicted) {
      const Eigen::ArrayXXd sq = (predicted - test.motor).array().square();
      Eigen::VectorXd out = Eigen::VectorXd::Zero(sq.cols());
      double total = 0;
      for (Eigen::Index r = 0; r < sq.rows(); ++r) {
        out += test_weights.at(r) * sq.row(r).transpose().matrix();
        total += test_weights[r];
      }
      return Eigen::VectorXd((out / total).cwiseSqrt());
    };
    c.weighted = true;
    c.he_rmse_weighted = weighted_rmse(he.predicted);
    c.uniform_rmse_weighted = weighted_rmse(uniform.predicted);
    c.difference_weighted = paired_bootstrap_rmse(he.predicted, uniform.predicted, test.motor, bootstrap_resamples,
                                                  bootstrap_seed, {}, test_weights);
  }
  c.he_params = he.network->shape().config;
  c.uniform_params = uniform.network->shape().config;
  return c;
}

HeStudyResult run_he_study(const std::vector<StudySamples>& folders, const HeStudyConfig& config) {
  config.validate();
  if (folders.empty()) throw std::invalid_argument("run_he_study: no samples folders");
  const auto start = std::chrono::steady_clock::now();
  struct Job {
    std::string factor, samples, level;
    double x;
    SampleSet train;
    const SampleSet* test;
    SampleSet quantised_test;  // quantisation: the test readings rounded too
    learner::HebbianConfig network;
    learner::SweepOptions sweep;
    std::vector<double> test_weights = {};
  };
  std::vector<Job> jobs;
  const StudySamples& first = folders.front();
  for (std::size_t f = 0; f < folders.size(); ++f)
    jobs.push_back({"rig", folders[f].label, folders[f].label, static_cast<double>(f), folders[f].train, &folders[f].test, {},
                    config.network, config.sweep_options});
  for (std::size_t i = 0; i < config.skews.size(); ++i) {
    const double k = config.skews[i];
    jobs.push_back({"skew", first.label, "k = " + he_format(k), k,
                    skew_resample(first.train, config.skew_column, k, first.train.size(), config.seed + 1000 + i),
                    &first.test, {}, config.network, config.sweep_options,
                    skew_weights_for(first.train, first.test, config.skew_column, k)});
  }
  for (int n : config.neurons) {
    Job job{"neurons", first.label, "N = " + std::to_string(n), static_cast<double>(n), first.train, &first.test, {},
            config.network, config.sweep_options};
    job.network.neurons_per_dim = n;
    const double scale = 10.0 / n;  // the grid keeps its sigmas in neuron spacings
    job.network.sigma *= scale;
    for (double& s : job.sweep.grid.sigma) s *= scale;
    jobs.push_back(std::move(job));
  }
  if (config.as_read && first.train_as_read)
    jobs.push_back({"lag", first.label, "head as read (lagging)", 1.0, *first.train_as_read, &first.test, {}, config.network,
                    config.sweep_options});
  for (int m : config.quantisation_multiples) {
    const double step = m * kPtuD46StepRad;
    Job job{"quantisation", first.label, std::to_string(m) + " x 185.1428\" (" + he_format(step * kDegPerRad, 3) + " deg)",
            step * kDegPerRad, quantise(first.train, {0, 1}, step), nullptr, quantise(first.test, {0, 1}, step),
            config.network, config.sweep_options};
    jobs.push_back(std::move(job));
  }

  HeStudyResult result;
  std::optional<ProgressBar> bar;
  if (config.progress) bar.emplace("he-study: conditions", static_cast<std::int64_t>(jobs.size()));
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    Job& job = jobs[j];
    if (bar) bar->update(static_cast<std::int64_t>(j), job.factor + " " + job.level);
    const SampleSet& test = job.test ? *job.test : job.quantised_test;
    HeStudyCondition c = run_he_condition(job.train, test, job.network, config.sweep, job.sweep,
                                          config.bootstrap_resamples, config.seed + j, job.test_weights);
    c.factor = job.factor;
    c.samples = job.samples;
    c.level = job.level;
    c.x = job.x;
    result.conditions.push_back(std::move(c));
  }
  if (bar) bar->finish();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.metrics = he_study_metrics(result, config);
  return result;
}

nlohmann::json he_study_metrics(const HeStudyResult& result, const HeStudyConfig& config) {
  nlohmann::json m;
  m["seed"] = config.seed;
  m["bootstrap_resamples"] = config.bootstrap_resamples;
  m["skew_family"] = "weight of training sample i proportional to exp(k * z_i), z = min-max normalised sensory column " +
                     std::to_string(config.skew_column) + "; drawn with replacement, as many as collected, kept in order";
  m["quantisation_step_rad"] = kPtuD46StepRad;
  m["wall_s"] = result.wall_s;
  nlohmann::json rows = nlohmann::json::array();
  for (const HeStudyCondition& c : result.conditions) {
    nlohmann::json r;
    r["factor"] = c.factor;
    r["samples"] = c.samples;
    r["level"] = c.level;
    r["x"] = c.x;
    r["train_samples"] = c.train_samples;
    r["test_samples"] = c.test_samples;
    r["he_rmse_deg"] = he_degrees(c.he_rmse);
    r["uniform_rmse_deg"] = he_degrees(c.uniform_rmse);
    r["he_minus_uniform_deg"] = {{"observed", he_degrees(c.difference.observed)},
                                 {"ci95_lo", he_degrees(c.difference.lo)},
                                 {"ci95_hi", he_degrees(c.difference.hi)},
                                 {"significant", {c.difference.significant(0), c.difference.significant(1)}}};
    std::vector<double> relative(c.he_rmse.size());
    for (Eigen::Index i = 0; i < c.he_rmse.size(); ++i) relative[i] = c.he_rmse[i] / c.uniform_rmse[i] - 1.0;
    r["he_relative_to_uniform"] = relative;
    if (c.weighted)
      r["test_weighted_as_training"] = {{"he_rmse_deg", he_degrees(c.he_rmse_weighted)},
                                        {"uniform_rmse_deg", he_degrees(c.uniform_rmse_weighted)},
                                        {"he_minus_uniform_deg",
                                         {{"observed", he_degrees(c.difference_weighted.observed)},
                                          {"ci95_lo", he_degrees(c.difference_weighted.lo)},
                                          {"ci95_hi", he_degrees(c.difference_weighted.hi)},
                                          {"significant", {c.difference_weighted.significant(0),
                                                           c.difference_weighted.significant(1)}}}}};
    for (const auto& [tag, p] : {std::pair{"he_params", &c.he_params}, std::pair{"uniform_params", &c.uniform_params}})
      r[tag] = {{"neurons_per_dim", p->neurons_per_dim}, {"sigma", p->sigma}, {"eta", p->eta},
                {"training_weight", p->training_weight}};
    rows.push_back(r);
  }
  m["conditions"] = rows;
  return m;
}

}  // namespace eyehand::protocols
