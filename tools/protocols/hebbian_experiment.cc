#include "tools/protocols/hebbian_experiment.h"

#include "tools/protocols/draws.h"
#include "tools/protocols/hebbian_report.h"
#include "tools/protocols/metrics.h"
#include "tools/protocols/paper_figures.h"
#include "tools/protocols/progress.h"
#include "model/core/units.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace eyehand::protocols {
namespace {

Progress bar_for(ProgressBar* bar) {
  if (!bar) return {};
  return [bar](long done, long) { bar->update(done); };
}

// Runs `collect` under a progress bar labelled `label` when progress is on.
template <typename F>
SampleSet with_progress(bool on, const std::string& label, long total, F&& collect) {
  std::optional<ProgressBar> bar;
  if (on) bar.emplace(label, total);
  SampleSet samples = collect(bar_for(bar ? &*bar : nullptr));
  if (bar) bar->finish();
  return samples;
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // kB on Linux
}

std::vector<double> in_degrees(const Eigen::VectorXd& v) {
  std::vector<double> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = v[i] * kDegPerRad;
  return out;
}

std::vector<double> as_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

// Per origin (joints, samples, RMSE and wrong direction per joint) and the spread over the
// origins: mean and standard deviation of each per-origin figure.
nlohmann::json origins_metrics(const std::vector<Stage2OriginResult>& origins) {
  nlohmann::json m;
  nlohmann::json rows = nlohmann::json::array();
  Eigen::Vector4d sum = Eigen::Vector4d::Zero(), sq = Eigen::Vector4d::Zero();
  for (const Stage2OriginResult& o : origins) {
    rows.push_back({{"origin", o.origin},
                    {"joints_deg", in_degrees(o.joints)},
                    {"samples", o.samples},
                    {"rmse_deg", in_degrees(o.rmse)},
                    {"wrong_direction", as_vector(o.wrong_direction)}});
    const Eigen::Vector4d v(o.rmse[0] * kDegPerRad, o.rmse[1] * kDegPerRad, o.wrong_direction[0], o.wrong_direction[1]);
    sum += v;
    sq += v.cwiseAbs2();
  }
  m["origins"] = rows;
  const double n = static_cast<double>(origins.size());
  if (n > 1) {
    const Eigen::Vector4d mean = sum / n;
    const Eigen::Vector4d sd = ((sq - n * mean.cwiseAbs2()) / (n - 1)).cwiseMax(0.0).cwiseSqrt();
    m["rmse_deg_mean"] = {mean[0], mean[1]};
    m["rmse_deg_sd"] = {sd[0], sd[1]};
    m["wrong_direction_mean"] = {mean[2], mean[3]};
    m["wrong_direction_sd"] = {sd[2], sd[3]};
  }
  return m;
}

// Success rate, final pixel and joint errors of a set of reaching trials.
nlohmann::json reach_metrics(const std::vector<ReachTrial>& trials) {
  nlohmann::json m;
  const int tests = static_cast<int>(trials.size());
  int successes = 0;
  Eigen::Vector3d pixel_sq = Eigen::Vector3d::Zero();
  Eigen::Vector2d joint_sq = Eigen::Vector2d::Zero();
  int measured = 0;
  for (const ReachTrial& t : trials) {
    successes += t.success ? 1 : 0;
    const Eigen::Vector2d joint_error = t.final_joints - t.target_joints;
    joint_sq += joint_error.cwiseAbs2();
    if (t.final_pixels.allFinite()) {
      pixel_sq += t.final_pixels.cwiseAbs2();
      ++measured;
    }
  }
  m["tests"] = tests;
  m["success_rate"] = tests ? static_cast<double>(successes) / tests : 0.0;
  m["hand_seen_tests"] = measured;
  if (measured > 0) {
    const Eigen::Vector3d rms = (pixel_sq / measured).cwiseSqrt();
    m["final_pixel_error_px"] = {{"dy", rms[0]}, {"dx_left", rms[1]}, {"dx_right", rms[2]}};
  }
  if (tests > 0) m["joint_error_deg"] = in_degrees((joint_sq / tests).cwiseSqrt());
  return m;
}

// How stage 2's changes spread (the paper's walk spreads them evenly), and the shape of
// the HE network's errors on the test and the training samples: which reading of the
// paper's wrong-direction ratio the simulator supports (docs/experiments.md).
void stage2_shape_metrics(nlohmann::json& m, const StageResult& stage2, Stage2Walk walk) {
  m["walk"] = stage2_walk_name(walk);
  if (stage2.train.size() == 0) return;
  const ChangeSpread spread = change_spread(stage2.train.motor, 0.5 * kRadPerDeg);
  m["changes"] = {{"median_abs_deg", in_degrees(spread.median_abs)}, {"share_below_0_5_deg", as_vector(spread.share_below)}};
  const auto tails = [](const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& actual) {
    const ErrorTails t = error_tails(predicted, actual);
    return nlohmann::json{{"kurtosis", as_vector(t.kurtosis)}, {"beyond_3_rmse", as_vector(t.beyond_3_rmse)}};
  };
  if (stage2.he.predicted.rows() == stage2.test.size() && stage2.test.size() > 0)
    m["he"]["error_tails"] = tails(stage2.he.predicted, stage2.test.motor);
  if (stage2.he.train_predicted.rows() == stage2.train.size())
    m["he"]["on_training"]["error_tails"] = tails(stage2.he.train_predicted, stage2.train.motor);
}

nlohmann::json metrics_of(const HebbianExperimentResult& r, const HebbianExperimentConfig& config) {
  nlohmann::json m;
  m["stage1"]["he"]["rmse_deg"] = in_degrees(r.stage1.he.rmse);
  m["stage1"]["uniform"]["rmse_deg"] = in_degrees(r.stage1.uniform.rmse);
  if (r.stage1_as_read_he.network) {
    m["stage1"]["he_as_read"]["rmse_deg"] = in_degrees(r.stage1_as_read_he.rmse);
    const learner::HebbianConfig& c = r.stage1_as_read_he.network->shape().config;
    m["stage1"]["he_as_read"]["params"] = {{"sigma", c.sigma}, {"eta", c.eta}, {"training_weight", c.training_weight}};
  }
  m["stage1"]["train_samples"] = r.stage1.train.size();
  m["stage1"]["test_samples"] = r.stage1.test.size();
  m["stage2"]["he"]["rmse_deg"] = in_degrees(r.stage2.he.rmse);
  m["stage2"]["he"]["wrong_direction"] = as_vector(r.stage2.he.wrong_direction);
  m["stage2"]["uniform"]["rmse_deg"] = in_degrees(r.stage2.uniform.rmse);
  m["stage2"]["uniform"]["wrong_direction"] = as_vector(r.stage2.uniform.wrong_direction);
  for (const auto& [tag, a] : {std::pair{"he", &r.stage2.he}, std::pair{"uniform", &r.stage2.uniform}}) {
    if (a->train_rmse.size() == 0) continue;
    m["stage2"][tag]["on_training"] = {{"rmse_deg", in_degrees(a->train_rmse)},
                                       {"wrong_direction", as_vector(a->train_wrong_direction)}};
  }
  if (r.stage2.train.size() > 0) {
    // Can one predictor have both the paper's RMSE and its wrong directions? The ratio a
    // change-independent error of that RMSE would give on these changes (metrics.h).
    const Eigen::Vector2d paper_sd = Eigen::Vector2d(kPaperStage2RmseDeg[0], kPaperStage2RmseDeg[1]) * kRadPerDeg;
    const double offset = config.stage2.motion.max_offset;
    Eigen::MatrixXd even(2001, 2);  // changes spread evenly over [-max_offset, max_offset]
    for (Eigen::Index i = 0; i < even.rows(); ++i)
      even.row(i).setConstant(-offset + 2 * offset * static_cast<double>(i) / static_cast<double>(even.rows() - 1));
    auto& j = m["stage2"]["change_independent_wrong_direction"];
    j["paper_rmse_on_training_changes"] =
        as_vector(change_independent_wrong_direction(r.stage2.train.motor, paper_sd, kWrongDirectionThresholdRad));
    j["paper_rmse_on_even_changes"] =
        as_vector(change_independent_wrong_direction(even, paper_sd, kWrongDirectionThresholdRad));
    if (r.stage2.he.train_rmse.size() == 2)
      j["our_rmse_on_training_changes"] = as_vector(
          change_independent_wrong_direction(r.stage2.train.motor, r.stage2.he.train_rmse, kWrongDirectionThresholdRad));
  }
  if (r.stage2.he.predicted.rows() == r.stage2.test.size() && r.stage2.test.size() > 0) {
    // Which change a joint's error grows with: its own, or the other joint's (read as its own).
    const std::vector<double> edges_deg = {0.0, 0.5, 1.5, 3.0, 4.5, 180.0};
    std::vector<double> edges;
    for (double e : edges_deg) edges.push_back(e * kRadPerDeg);
    auto& j = m["stage2"]["he"]["error_by_change"];
    j["edges_deg"] = edges_deg;
    for (int joint = 0; joint < 2; ++joint) {
      for (const auto& [name, key] : {std::pair{"by_own_change", joint}, std::pair{"by_other_change", 1 - joint}}) {
        std::vector<double> rms = rmse_by_magnitude(r.stage2.he.predicted, r.stage2.test.motor, joint,
                                                    r.stage2.test.motor.col(key), edges);
        for (double& v : rms) v *= kDegPerRad;
        j[name].push_back(rms);
      }
    }
  }
  stage2_shape_metrics(m["stage2"], r.stage2, config.stage2.motion.walk);
  if (r.stage2_conditioned_he.network) {
    auto& j = m["stage2"]["he_conditioned"];
    j["rmse_deg"] = in_degrees(r.stage2_conditioned_he.rmse);
    j["wrong_direction"] = as_vector(r.stage2_conditioned_he.wrong_direction);
    const learner::HebbianConfig& c = r.stage2_conditioned_he.network->shape().config;
    j["params"] = {{"sigma", c.sigma}, {"eta", c.eta}, {"training_weight", c.training_weight},
                   {"sensory_neurons", c.sensory_neurons}};
    const learner::SweepResult& sweep = r.stage2_conditioned_he.sweep;
    if (!sweep.rows.empty()) j["sweep_score"] = sweep.rows[sweep.best].score;  // cross-validated, training samples
  }
  m["stage2"]["train_samples"] = r.stage2.train.size();
  // How well any single map from pixel differences to joint changes can do on these
  // samples, against one map per origin: the limit of stage 2's design on this rig.
  const AffineFitResidual affine = affine_fit_residual(r.stage2.train.sensory, r.stage2.train.motor, r.stage2.train.group);
  m["stage2"]["affine_residual_deg"]["one_map"] = in_degrees(affine.global);
  if (affine.per_group.size() == 2) m["stage2"]["affine_residual_deg"]["map_per_origin"] = in_degrees(affine.per_group);
  m["stage2"]["test_samples"] = r.stage2.test.size();
  for (const auto* stage : {&r.stage1, &r.stage2}) {
    const char* key = stage == &r.stage1 ? "stage1" : "stage2";
    for (const auto* alloc : {&stage->he, &stage->uniform}) {
      const learner::HebbianConfig& c = alloc->network->shape().config;
      m[key][alloc == &stage->he ? "he" : "uniform"]["params"] = {
          {"sigma", c.sigma}, {"eta", c.eta}, {"training_weight", c.training_weight}, {"neurons_per_dim", c.neurons_per_dim}};
    }
  }
  // HE against uniform on the same test samples, with a 95 % interval.
  for (const auto* stage : {&r.stage1, &r.stage2}) {
    const bool second = stage == &r.stage2;
    const PairedDifference d =
        paired_bootstrap_rmse(stage->he.predicted, stage->uniform.predicted, stage->test.motor, config.bootstrap_resamples,
                              config.bootstrap_seed + (second ? 1 : 0), second ? stage->test.group : std::vector<int>{});
    auto& j = m[second ? "stage2" : "stage1"]["he_minus_uniform_rmse_deg"];
    j["observed"] = in_degrees(d.observed);
    j["ci95_lo"] = in_degrees(d.lo);
    j["ci95_hi"] = in_degrees(d.hi);
    j["significant"] = {d.significant(0), d.significant(1)};
    j["resampled"] = second ? "origins" : "test poses";
  }
  m["stage2"]["he"]["per_origin"] = origins_metrics(r.stage2_origins);
  if (!r.stage2_paper_origins.empty()) m["stage2"]["he"]["paper_protocol"] = origins_metrics(r.stage2_paper_origins);
  m["reach"] = reach_metrics(r.reach);
  if (!r.reach_gains.empty()) {
    m["reach_damped"] = reach_metrics(r.reach_damped);
    m["reach_damped"]["stage2_gain"] = r.reach_gain;
    nlohmann::json choice = nlohmann::json::array();
    for (const ReachGainTrial& g : r.reach_gains)
      choice.push_back({{"gain", g.gain},
                        {"successes", g.successes},
                        {"mean_final_px", std::isfinite(g.mean_final_px) ? nlohmann::json(g.mean_final_px) : nlohmann::json()}});
    m["reach_damped"]["gain_choice"] = choice;
    m["reach_damped"]["gain_choice_trials"] = config.reach_gain_trials;
    m["reach_damped"]["gain_tie_px"] = kReachGainTiePx;
  }
  // Which seed every draw came from, by role (tools/protocols/draws.h): the test sets are
  // test draws, the gain's choice a validation draw; as JSON strings, being 64-bit.
  auto& draws = m["draws"];
  draws["training"] = {{"stage1", std::to_string(config.stage1.seed)}, {"stage2", std::to_string(config.stage2.seed)}};
  draws["test"] = {{"stage1_poses", std::to_string(test_seed(config.stage1.seed, TestDraw::stage1_poses))},
                   {"stage2", std::to_string(stage2_test_protocol(config).seed)},
                   {"stage2_paper", std::to_string(stage2_paper_test_protocol(config).seed)},
                   {"reach_targets", std::to_string(reach_test_protocol(config.reach).seed)}};
  if (!r.reach_gains.empty())
    draws["validation"] = {{"reach_gain", std::to_string(reach_validation_protocol(config.reach, config.reach_gain_trials).seed)}};
  m["timing"]["wall_s"] = r.wall_s;
  m["timing"]["control_ticks"] = r.control_ticks;
  m["timing"]["region_frames"] = r.region_frames;
  m["timing"]["whole_rereads"] = r.whole_rereads;
  m["timing"]["tick_s"] = config.hand_eye.fixation.tick_s;
  for (const auto& [name, seconds] : r.phase_s) m["timing"]["phases_s"][name] = seconds;
  m["timing"]["realtime_factor"] =
      r.wall_s > 0 ? r.control_ticks * config.hand_eye.fixation.tick_s / r.wall_s : 0.0;
  m["memory"]["peak_rss_mb"] = r.peak_rss_kb / 1024.0;
  return m;
}

}  // namespace

HebbianExperimentConfig HebbianExperimentConfig::full() { return HebbianExperimentConfig{}; }

HebbianExperimentConfig with_roles(HebbianExperimentConfig config, const RigRoles& roles) {
  config.stage1.motion.lower = roles.stage1.lower;
  config.stage1.motion.upper = roles.stage1.upper;
  config.stage2.lower = config.reach.lower = roles.stage2.lower;
  config.stage2.upper = config.reach.upper = roles.stage2.upper;
  config.validate();
  return config;
}

HebbianExperimentConfig HebbianExperimentConfig::quick() {
  HebbianExperimentConfig c = full();
  c.stage1.training_samples = 2000;
  c.stage1.test_poses = 40;
  c.stage2.origins = 15;
  c.stage2.samples_per_origin = 100;
  c.reach.tests = 10;
  c.reach_gains = {1.0, 0.5};
  c.stage2_paper_origins = 2;
  c.reach_gain_trials = 3;
  c.sweep_options.grid.sigma = {0.035, 0.05, 0.075};
  c.sweep_options.grid.eta = {0.01, 0.1};
  c.sweep_options.grid.training_weight = {10.0};
  return c;
}

void HebbianExperimentConfig::validate() const {
  hand_eye.validate();
  stage1.validate();
  stage2.validate();
  reach.validate();
  for (double g : reach_gains)
    if (!(g > 0 && g <= 1)) throw std::invalid_argument("reach_gains: " + std::to_string(g) + " is not in (0, 1]");
  if (!reach_gains.empty() && reach_gain_trials < 1) throw std::invalid_argument("reach_gain_trials must be positive");
  require_run_seed(stage1.seed, "stage1.seed");
  require_run_seed(stage2.seed, "stage2.seed");
  require_run_seed(reach.seed, "reach.seed");
  if (stage2_paper_origins < 0) throw std::invalid_argument("stage2_paper_origins must not be negative");
  if (stage2_conditioned_neurons != 0 && (stage2_conditioned_neurons < 2 || stage2_conditioned_neurons > 40))
    throw std::invalid_argument("stage2_conditioned_neurons: " + std::to_string(stage2_conditioned_neurons) +
                                " is neither 0 (off) nor in [2, 40]");
  if (bootstrap_resamples < 10) throw std::invalid_argument("bootstrap_resamples must be at least 10");
  network.validate();
  sweep_options.validate();
}

AllocationResult train_allocation(const SampleSet& train, learner::HebbianConfig config,
                                  learner::Allocation allocation, bool sweep,
                                  const learner::SweepOptions& sweep_options,
                                  const learner::LinearScaler& motor_range) {
  AllocationResult result;
  config.sensory_allocation = allocation;
  if (sweep) {
    result.sweep = learner::sweep_hebbian(config, train.sensory, train.motor, sweep_options, motor_range);
    config = result.sweep.best_config;
  }
  result.network.emplace(learner::fit_hebbian(config, train.sensory, train.motor, motor_range));
  return result;
}

void evaluate_allocation(AllocationResult& result, const SampleSet& test, double threshold) {
  result.predicted = result.network->predict_rows(test.sensory);
  result.rmse = rmse(result.predicted, test.motor);
  result.wrong_direction = wrong_direction_ratio(result.predicted, test.motor, threshold);
}

void evaluate_on_training(AllocationResult& result, const SampleSet& train, double threshold) {
  result.train_predicted = result.network->predict_rows(train.sensory);
  result.train_rmse = rmse(result.train_predicted, train.motor);
  result.train_wrong_direction = wrong_direction_ratio(result.train_predicted, train.motor, threshold);
}

learner::LinearScaler stage1_motor_range(const HebbianExperimentConfig& config) {
  return learner::LinearScaler::from_range(config.stage1.motion.lower, config.stage1.motion.upper);
}

learner::LinearScaler stage2_motor_range(const HebbianExperimentConfig& config) {
  const double offset = config.stage2.motion.max_offset;
  return learner::LinearScaler::from_range(Eigen::Vector2d::Constant(-offset), Eigen::Vector2d::Constant(offset));
}

Stage2Protocol stage2_test_protocol(const HebbianExperimentConfig& config) {
  Stage2Protocol test = config.stage2;
  test.origins = std::max(3, config.stage2.origins / 4);
  test.seed = test_seed(config.stage2.seed, TestDraw::stage2);
  return test;
}

Stage2Protocol stage2_paper_test_protocol(const HebbianExperimentConfig& config) {
  Stage2Protocol paper = config.stage2;
  paper.origins = config.stage2_paper_origins;
  paper.samples_per_origin = 200;
  paper.seed = test_seed(config.stage2.seed, TestDraw::stage2_paper);
  return paper;
}

ReachProtocol reach_test_protocol(const ReachProtocol& reach) {
  ReachProtocol test = reach;
  test.seed = test_seed(reach.seed, TestDraw::reach_targets);
  return test;
}

ReachProtocol reach_validation_protocol(const ReachProtocol& reach, int trials) {
  ReachProtocol validation = reach;
  validation.tests = trials;
  validation.seed = validation_seed(reach.seed, 0);
  return validation;
}

void fit_and_evaluate(StageResult& stage, const learner::HebbianConfig& base, bool sweep,
                      const learner::SweepOptions& sweep_options, const learner::LinearScaler& motor_range,
                      double wrong_direction_threshold) {
  stage.he = train_allocation(stage.train, base, learner::Allocation::histogram_equalised, sweep, sweep_options,
                              motor_range);
  stage.uniform = train_allocation(stage.train, base, learner::Allocation::uniform, sweep, sweep_options, motor_range);
  evaluate_allocation(stage.he, stage.test, wrong_direction_threshold);
  evaluate_allocation(stage.uniform, stage.test, wrong_direction_threshold);
}

std::vector<Stage2OriginResult> per_origin(const SampleSet& test, const Eigen::MatrixXd& predicted, double threshold) {
  if (predicted.rows() != test.size())
    throw std::invalid_argument("per_origin: " + std::to_string(predicted.rows()) + " predictions for " +
                                std::to_string(test.size()) + " samples");
  std::map<int, std::vector<int>> rows;
  for (int i = 0; i < test.size(); ++i) rows[test.group[i]].push_back(i);
  std::vector<Stage2OriginResult> out;
  for (const auto& [g, r] : rows) {
    Eigen::MatrixXd p(r.size(), 2), a(r.size(), 2);
    for (std::size_t k = 0; k < r.size(); ++k) {
      p.row(k) = predicted.row(r[k]);
      a.row(k) = test.motor.row(r[k]);
    }
    Stage2OriginResult o;
    o.origin = g;
    if (g >= 0 && g < static_cast<int>(test.origins.size())) o.joints = test.origins[g];
    o.samples = static_cast<int>(r.size());
    o.rmse = rmse(p, a);
    o.wrong_direction = wrong_direction_ratio(p, a, threshold);
    out.push_back(o);
  }
  return out;
}

SampleSet with_origin_posture(const SampleSet& samples) {
  SampleSet out = samples;
  out.sensory_names.push_back("origin_joint0_rad");
  out.sensory_names.push_back("origin_joint1_rad");
  out.sensory.conservativeResize(Eigen::NoChange, samples.sensory.cols() + 2);
  for (int i = 0; i < samples.size(); ++i) {
    const int g = samples.group.at(i);
    if (g < 0 || g >= static_cast<int>(samples.origins.size()))
      throw std::invalid_argument("with_origin_posture: sample " + std::to_string(i) + " belongs to origin " +
                                  std::to_string(g) + " of " + std::to_string(samples.origins.size()));
    out.sensory.row(i).tail<2>() = samples.origins[g].transpose();
  }
  return out;
}

std::vector<ReachGainTrial> measure_reach_gains(HandEyeLoop& loop, const learner::HebbianNetwork& stage1,
                                                const learner::HebbianNetwork& stage2, const ReachProtocol& given,
                                                const std::vector<double>& gains) {
  require_selection_draw(given.seed, "reaching-gain selection");
  if (gains.empty()) throw std::invalid_argument("reaching-gain selection: no candidate gains");
  ReachProtocol protocol = given;
  std::vector<ReachGainTrial> out;
  for (double gain : gains) {
    protocol.stage2_gain = gain;
    ReachGainTrial g;
    g.gain = gain;
    double sum = 0;
    int seen = 0;
    for (const ReachTrial& t : run_reaching(loop, stage1, stage2, protocol)) {
      g.successes += t.success ? 1 : 0;
      if (t.final_pixels.allFinite()) {
        sum += t.final_pixels.norm();
        ++seen;
      }
    }
    g.mean_final_px = seen ? sum / seen : std::numeric_limits<double>::infinity();
    out.push_back(g);
  }
  return out;
}

double best_reach_gain(const std::vector<ReachGainTrial>& measured) {
  if (measured.empty()) throw std::invalid_argument("best_reach_gain: nothing measured");
  int most = measured.front().successes;
  for (const ReachGainTrial& g : measured) most = std::max(most, g.successes);
  double smallest = std::numeric_limits<double>::infinity();
  for (const ReachGainTrial& g : measured)
    if (g.successes == most) smallest = std::min(smallest, g.mean_final_px);
  const ReachGainTrial* best = nullptr;
  for (const ReachGainTrial& g : measured) {
    if (g.successes != most) continue;
    // Tied: within kReachGainTiePx of the smallest (every one, when none saw the hand).
    const bool tied = std::isinf(smallest) || g.mean_final_px <= smallest + kReachGainTiePx;
    if (tied && (!best || g.gain > best->gain)) best = &g;
  }
  return best->gain;
}

HebbianExperimentResult run_hebbian_experiment(rig::Rig& rig, const HebbianExperimentConfig& given,
                                               const std::filesystem::path& out, const std::string& rig_label) {
  given.validate();
  const auto start = std::chrono::steady_clock::now();
  HebbianExperimentResult result;
  HandEyeLoop loop(rig, given.hand_eye);
  const HebbianExperimentConfig config = with_roles(given, loop.roles());
  const bool bars = config.progress;
  // Wall time per phase, for metrics.json: where a run's time goes.
  auto phase_start = start;
  auto phase_done = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    result.phase_s.emplace_back(name, std::chrono::duration<double>(now - phase_start).count());
    phase_start = now;
  };
  const double wrong_threshold = kWrongDirectionThresholdRad;

  // Every collection must have found the hand: else say how often the head had it
  // before anything trains on nothing.
  FixationTally tally = FixationTally::of(loop);
  auto collected = [&](const SampleSet& samples, const std::string& what) {
    require_samples(samples, FixationTally::of(loop).since(tally), what, loop.roles());
    tally = FixationTally::of(loop);
  };
  // Stage 1.
  result.stage1.train = with_progress(bars, "stage 1: training data", config.stage1.training_samples,
                                      [&](const Progress& p) {
                                        return collect_stage1_training(loop, config.stage1, p, &result.stage1_as_read);
                                      });
  collected(result.stage1.train, "stage 1: training data");
  result.stage1.test = with_progress(bars, "stage 1: test poses", config.stage1.test_poses,
                                     [&](const Progress& p) { return collect_stage1_test(loop, config.stage1, p); });
  collected(result.stage1.test, "stage 1: test poses");
  phase_done("stage1_collect");
  fit_and_evaluate(result.stage1, config.network, config.sweep, config.sweep_options, stage1_motor_range(config),
                   wrong_threshold);
  result.stage1_as_read_he = train_allocation(result.stage1_as_read, config.network, learner::Allocation::histogram_equalised,
                                              config.sweep, config.sweep_options, stage1_motor_range(config));
  evaluate_allocation(result.stage1_as_read_he, result.stage1.test, wrong_threshold);
  phase_done("stage1_sweep_and_fit");

  // Stage 2: training origins, then other origins for the test.
  const long stage2_total = static_cast<long>(config.stage2.origins) * config.stage2.samples_per_origin;
  result.stage2.train = with_progress(bars, "stage 2: training data", stage2_total,
                                      [&](const Progress& p) { return collect_stage2(loop, config.stage2, p); });
  collected(result.stage2.train, "stage 2: training data");
  const Stage2Protocol test_protocol = stage2_test_protocol(config);
  result.stage2.test = with_progress(bars, "stage 2: test data",
                                     static_cast<long>(test_protocol.origins) * test_protocol.samples_per_origin,
                                     [&](const Progress& p) { return collect_stage2(loop, test_protocol, p); });
  collected(result.stage2.test, "stage 2: test data");
  phase_done("stage2_collect");
  fit_and_evaluate(result.stage2, config.network, config.sweep, config.sweep_options, stage2_motor_range(config),
                   wrong_threshold);
  evaluate_on_training(result.stage2.he, result.stage2.train, wrong_threshold);
  evaluate_on_training(result.stage2.uniform, result.stage2.train, wrong_threshold);
  phase_done("stage2_sweep_and_fit");
  result.stage2_origins = per_origin(result.stage2.test, result.stage2.he.predicted, wrong_threshold);
  if (config.stage2_conditioned_neurons > 0) {
    learner::HebbianConfig conditioned = config.network;
    const int n = conditioned.neurons_per_dim, k = config.stage2_conditioned_neurons;
    conditioned.sensory_neurons = {n, n, n, k, k};
    result.stage2_conditioned_he =
        train_allocation(with_origin_posture(result.stage2.train), conditioned, learner::Allocation::histogram_equalised,
                         config.sweep, config.sweep_options, stage2_motor_range(config));
    evaluate_allocation(result.stage2_conditioned_he, with_origin_posture(result.stage2.test), wrong_threshold);
    phase_done("stage2_conditioned");
  }

  // Merged closed loop with the histogram-equalised networks.
  {
    std::optional<ProgressBar> bar;
    if (bars) bar.emplace("reaching", config.reach.tests);
    result.reach = run_reaching(loop, *result.stage1.he.network, *result.stage2.he.network,
                                reach_test_protocol(config.reach), bar_for(bar ? &*bar : nullptr));
  }
  phase_done("reach");

  // Ours: the damped step, its gain chosen on other targets than the test's.
  if (!config.reach_gains.empty()) {
    result.reach_gains = measure_reach_gains(loop, *result.stage1.he.network, *result.stage2.he.network,
                                             reach_validation_protocol(config.reach, config.reach_gain_trials),
                                             config.reach_gains);
    result.reach_gain = best_reach_gain(result.reach_gains);
    ReachProtocol damped = reach_test_protocol(config.reach);
    damped.stage2_gain = result.reach_gain;
    std::optional<ProgressBar> bar;
    if (bars) bar.emplace("reaching, damped step", config.reach.tests);
    result.reach_damped = run_reaching(loop, *result.stage1.he.network, *result.stage2.he.network, damped,
                                       bar_for(bar ? &*bar : nullptr));
    phase_done("reach_damped");
  }

  // After the reaching runs, so that they start from where they always did.
  if (config.stage2_paper_origins > 0) {
    const Stage2Protocol paper = stage2_paper_test_protocol(config);
    result.stage2_paper_test = with_progress(bars, "stage 2: the paper's test", static_cast<long>(paper.origins) * 200,
                                             [&](const Progress& p) { return collect_stage2(loop, paper, p); });
    result.stage2_paper_origins = per_origin(
        result.stage2_paper_test, result.stage2.he.network->predict_rows(result.stage2_paper_test.sensory), wrong_threshold);
    phase_done("stage2_paper_test");
  }

  result.control_ticks = loop.ticks();
  result.region_frames = loop.region_frames();
  result.whole_rereads = loop.whole_rereads();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.peak_rss_kb = peak_rss_kb();
  result.metrics = metrics_of(result, config);
  write_hebbian_outputs(result, config, out, rig_label);
  return result;
}

}  // namespace eyehand::protocols
