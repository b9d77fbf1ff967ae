// The first paper's experiments: eyehand train / evaluate / reach / reproduce.
#include "learner/hebbian_io.h"
#include "rig/load.h"
#include "rig/output_folder.h"
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"
#include "tools/eyehand/stop_on_signal.h"
#include "tools/protocols/completion.h"
#include "tools/protocols/hebbian_experiment.h"
#include "tools/protocols/hebbian_report.h"
#include "tools/protocols/progress.h"
#include "tools/serve/watch_observer.h"
#include "model/core/units.h"

#include <map>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

namespace eyehand::cli {
namespace {

namespace fs = std::filesystem;
using protocols::HebbianExperimentConfig;

struct CommonOptions {
  std::string rig = default_rig_path();
  std::string out;
  bool quick = false;
  std::optional<std::uint64_t> seed;
  // The network's shape and hyper-parameters (train, reproduce): a fixed sigma or eta
  // narrows the training-data sweep to that one value.
  std::optional<int> neurons;
  std::optional<double> sigma, eta;
  // Training sizes (train): replace the preset's (--quick or the paper's).
  std::optional<int> stage1_samples, stage2_origins, stage2_samples;
  std::string stage2_walk = "even";  // train, reproduce: protocols::parse_stage2_walk
  std::optional<int> reach_tests;  // reproduce: reaching targets
  // reproduce: neurons along each arm-posture dimension of stage 2 seeing the origin's
  // posture (ours); 0: not trained.
  std::optional<int> context_neurons;
  bool force = false;
  // train, evaluate, reach: the live viewer's port while the run goes (0: any free port);
  // unset: no viewer.
  std::optional<int> serve_port;
};

void add_hebbian_options(CLI::App& app, CommonOptions& o, const std::string& out_help) {
  app.add_option("--rig", o.rig, "rig description (YAML), URDF or recording folder")->capture_default_str();
  app.add_option("--out", o.out, out_help)->required();
  app.add_flag("--quick", o.quick, "smaller runs: minutes instead of the paper's sizes");
  app.add_option("--seed", o.seed, "replaces the rig's seed and seeds the protocols (default: the rig's seed)")
      ->check(seed_value());
  add_force_flag(app, o.force);
  add_release_flag(app);
}

// What train and reproduce collect: the sizes and stage 2's walk.
void add_training_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--stage1-samples", o.stage1_samples, "stage-1 training samples (default 7000, quick 2000)")
      ->check(CLI::Range(10, 10000000));
  app.add_option("--stage2-origins", o.stage2_origins, "stage-2 origins (default 45, quick 15)")->check(CLI::Range(1, 100000));
  app.add_option("--stage2-samples", o.stage2_samples, "stage-2 samples per origin (default 100)")
      ->check(CLI::Range(2, 1000000));
  app.add_option("--stage2-walk", o.stage2_walk,
                 "stage 2's arm motion around each origin: even (changes spread evenly over +-6 deg, the "
                 "paper's) or straight (straight lines toward random goals; changes pile up near zero)")
      ->check(CLI::IsMember({"even", "straight"}))
      ->capture_default_str();
}

void add_network_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--neurons", o.neurons, "neurons per dimension N of both networks (default 10)")->check(CLI::Range(2, 40));
  app.add_option("--sigma", o.sigma, "tuning width in normalised units (fixes it; default: swept on training data)")
      ->check(positive_up_to(100, ""));
  app.add_option("--eta", o.eta, "learning rate (fixes it; default: swept on training data)")->check(positive_up_to(100, ""));
}

std::uint64_t run_seed(const CommonOptions& o) {
  return o.seed ? *o.seed : rig::rig_config_for(o.rig).seed;
}

HebbianExperimentConfig experiment_config(const CommonOptions& o) {
  HebbianExperimentConfig config = o.quick ? HebbianExperimentConfig::quick() : HebbianExperimentConfig::full();
  // Without --seed the rig's seed seeds the protocols too, so that no --seed is --seed
  // of the rig's seed (1 in the shipped rigs) to the bit.
  const std::uint64_t seed = run_seed(o);
  config.stage1.seed = seed;
  config.stage2.seed = seed + 1;
  config.reach.seed = seed + 2;
  config.network.seed = seed + 3;
  config.sweep_options.seed = seed + 4;
  config.stage2.motion.walk = protocols::parse_stage2_walk(o.stage2_walk);
  if (o.stage1_samples) config.stage1.training_samples = *o.stage1_samples;
  if (o.stage2_origins) config.stage2.origins = *o.stage2_origins;
  if (o.stage2_samples) config.stage2.samples_per_origin = *o.stage2_samples;
  if (o.reach_tests) config.reach.tests = *o.reach_tests;
  if (o.neurons) config.network.neurons_per_dim = *o.neurons;
  if (o.context_neurons) config.stage2_conditioned_neurons = *o.context_neurons;
  if (o.sigma) config.network.sigma = *o.sigma, config.sweep_options.grid.sigma = {*o.sigma};
  if (o.eta) config.network.eta = *o.eta, config.sweep_options.grid.eta = {*o.eta};
  config.validate();
  return config;
}

// Every command here locks its output folder first (a refused folder costs no simulation
// time) and keeps it locked to the end; `networks` is read by the run, so --force may not
// empty a folder that holds it.
rig::OutputFolder prepare_out(const CommonOptions& o, const std::string& networks = "") {
  return rig::prepare_output_folder(o.out, o.force, "--out", {o.rig, networks});
}

std::unique_ptr<rig::Rig> open_active_rig(const CommonOptions& o) {
  auto rig = open_moving_rig(o.rig, run_seed(o));
  rig->activate();
  return rig;
}

protocols::Progress bar(std::optional<protocols::ProgressBar>& holder, const std::string& label, long total) {
  holder.emplace(label, total);
  return [&holder](long done, long) { holder->update(done); };
}

void print_pair(const std::string& label, const Eigen::VectorXd& v, double scale, const char* unit) {
  std::printf("%-44s %8.3f %8.3f %s\n", label.c_str(), v[0] * scale, v[1] * scale, unit);
}

// --serve PORT: the live viewer watches `loop` while `command` runs (tools/serve/); null
// without the option. Keep it beside the loop: it stops when it goes out of scope.
std::unique_ptr<serve::WatchServer> watch(const CommonOptions& o, rig::Rig& rig, protocols::HandEyeLoop& loop,
                                          const char* command) {
  if (!o.serve_port) return nullptr;
  serve::ServerOptions server;
  server.port = *o.serve_port;
  auto viewer = std::make_unique<serve::WatchServer>(rig, command, server);
  loop.set_observer(&viewer->observer());
  std::printf("viewer: %s (while %s runs)\n", viewer->url().c_str(), command);
  std::fflush(stdout);
  return viewer;
}

void add_serve_option(CLI::App& app, CommonOptions& o) {
  app.add_option("--serve", o.serve_port, "watch the run in a browser: the live viewer on this port of localhost (0: any free port)")
      ->check(CLI::Range(0, 65535));
}

// Says how often the head had the hand while `samples` were collected (from `tally` on),
// and throws when that gave none; returns the tally for the next collection.
protocols::FixationTally report_fixation(const protocols::HandEyeLoop& loop, const protocols::FixationTally& tally,
                                         const protocols::SampleSet& samples, const std::string& what) {
  const protocols::FixationTally during = protocols::FixationTally::of(loop).since(tally);
  std::printf("%s: %s; %d samples\n", what.c_str(), during.text().c_str(), samples.size());
  protocols::require_samples(samples, during, what, loop.roles());
  return protocols::FixationTally::of(loop);
}

int run_train(const CommonOptions& o) {
  const HebbianExperimentConfig options = experiment_config(o);  // a refused setting costs no renderer
  const rig::OutputFolder out_folder = prepare_out(o);
  StoppableRig rig(open_active_rig(o));  // Ctrl-C stops it (tools/eyehand/stop_on_signal.h)
  protocols::HandEyeLoop loop(*rig, options.hand_eye);
  const HebbianExperimentConfig config = protocols::with_roles(options, loop.roles());
  const auto viewer = watch(o, *rig, loop, "train");
  std::optional<protocols::ProgressBar> b1, b2;
  auto tally = protocols::FixationTally::of(loop);
  const auto s1 = protocols::collect_stage1_training(loop, config.stage1,
                                                     bar(b1, "stage 1: training data", config.stage1.training_samples));
  b1->finish();
  tally = report_fixation(loop, tally, s1, "stage 1: training data");
  const auto s2 = protocols::collect_stage2(
      loop, config.stage2, bar(b2, "stage 2: training data", long(config.stage2.origins) * config.stage2.samples_per_origin));
  b2->finish();
  report_fixation(loop, tally, s2, "stage 2: training data");
  rig->deactivate();  // the normal end: a recording is complete only from here
  const fs::path out(o.out);
  for (int stage = 1; stage <= 2; ++stage) {
    const auto& samples = stage == 1 ? s1 : s2;
    const auto range = stage == 1 ? protocols::stage1_motor_range(config) : protocols::stage2_motor_range(config);
    const fs::path dir = out / ("stage" + std::to_string(stage));
    fs::create_directories(dir);
    protocols::write_samples_csv(dir / "train_raw.csv", samples);
    for (auto allocation : {learner::Allocation::histogram_equalised, learner::Allocation::uniform}) {
      const auto result = protocols::train_allocation(samples, config.network, allocation, config.sweep,
                                                      config.sweep_options, range);
      const std::string tag = allocation == learner::Allocation::uniform ? "uniform" : "he";
      learner::save_hebbian(*result.network, (dir / ("network_" + tag + ".ehn")).string());
      learner::write_training_samples_csv((dir / ("training_samples_" + tag + ".csv")).string(),
                                          result.network->shape(), samples.sensory, samples.motor);
    }
    std::printf("stage %d: %d training samples, networks in %s\n", stage, samples.size(), dir.c_str());
  }
  // Last: evaluate and reach take the folder only with every network in place.
  protocols::write_completion_manifest(out, "train");
  return 0;
}

// `dir` was written by train or reproduce; a folder left by an interrupted run is refused.
learner::HebbianNetwork load_network(const fs::path& dir, int stage, const std::string& tag) {
  protocols::require_complete_folder(dir);
  return learner::load_hebbian((dir / ("stage" + std::to_string(stage)) / ("network_" + tag + ".ehn")).string());
}

int run_evaluate(const CommonOptions& o, const std::string& networks) {
  HebbianExperimentConfig config = experiment_config(o);
  const rig::OutputFolder out_folder = prepare_out(o, networks);
  // Load before the rig: a corrupt network file fails before any robot time is spent.
  protocols::AllocationResult results[2][2];
  const char* tags[] = {"he", "uniform"};
  for (int stage = 0; stage < 2; ++stage)
    for (int a = 0; a < 2; ++a) results[stage][a].network.emplace(load_network(networks, stage + 1, tags[a]));
  StoppableRig rig(open_active_rig(o));  // Ctrl-C stops it (tools/eyehand/stop_on_signal.h)
  protocols::HandEyeLoop loop(*rig, config.hand_eye);
  config = protocols::with_roles(config, loop.roles());
  const auto viewer = watch(o, *rig, loop, "evaluate");
  std::optional<protocols::ProgressBar> b1, b2;
  auto tally = protocols::FixationTally::of(loop);
  const auto test1 = protocols::collect_stage1_test(loop, config.stage1, bar(b1, "stage 1: test poses", config.stage1.test_poses));
  b1->finish();
  tally = report_fixation(loop, tally, test1, "stage 1: test poses");
  const auto test_protocol = protocols::stage2_test_protocol(config);
  const auto test2 = protocols::collect_stage2(
      loop, test_protocol, bar(b2, "stage 2: test data", long(test_protocol.origins) * test_protocol.samples_per_origin));
  b2->finish();
  report_fixation(loop, tally, test2, "stage 2: test data");
  rig->deactivate();
  nlohmann::json metrics;
  for (int stage = 0; stage < 2; ++stage) {
    for (int a = 0; a < 2; ++a) {
      auto& r = results[stage][a];
      protocols::evaluate_allocation(r, stage == 0 ? test1 : test2, protocols::kWrongDirectionThresholdRad);
      const std::string key = "stage" + std::to_string(stage + 1);
      metrics[key][tags[a]]["rmse_deg"] = {r.rmse[0] * kDegPerRad, r.rmse[1] * kDegPerRad};
      print_pair(key + " " + tags[a] + " RMSE", r.rmse, kDegPerRad, "deg");
      if (stage == 1) {
        metrics[key][tags[a]]["wrong_direction"] = {r.wrong_direction[0], r.wrong_direction[1]};
        print_pair(key + " " + tags[a] + " wrong direction", r.wrong_direction, 100.0, "%");
      }
    }
  }
  protocols::write_file_atomically(fs::path(o.out) / "evaluation.json", metrics.dump(2) + "\n");
  return 0;
}

int run_reach(const CommonOptions& o, const std::string& networks, int tests, protocols::ReachTarget target, double gain) {
  HebbianExperimentConfig config = experiment_config(o);
  if (tests > 0) config.reach.tests = tests;
  config.reach.target = target;
  config.reach.stage2_gain = gain;
  const rig::OutputFolder out_folder = prepare_out(o, networks);
  const auto stage1 = load_network(networks, 1, "he");
  const auto stage2 = load_network(networks, 2, "he");
  StoppableRig rig(open_active_rig(o));  // Ctrl-C stops it (tools/eyehand/stop_on_signal.h)
  protocols::HandEyeLoop loop(*rig, config.hand_eye);
  config = protocols::with_roles(config, loop.roles());
  const auto viewer = watch(o, *rig, loop, "reach");
  std::optional<protocols::ProgressBar> b;
  // The reproduce run's test targets for this seed (reach_test_protocol).
  const auto trials = protocols::run_reaching(loop, stage1, stage2, protocols::reach_test_protocol(config.reach),
                                              bar(b, "reaching", config.reach.tests));
  b->finish();
  rig->deactivate();
  int successes = 0;
  Eigen::Vector2d joint_sq = Eigen::Vector2d::Zero();
  for (const auto& t : trials) {
    successes += t.success;
    joint_sq += (t.final_joints - t.target_joints).cwiseAbs2();
  }
  const Eigen::VectorXd joint_rms = (joint_sq / std::max<std::size_t>(1, trials.size())).cwiseSqrt();
  std::printf("reaching: %d of %zu tests within %.0f px\n", successes, trials.size(), config.reach.success_px);
  print_pair("final joint error RMS", joint_rms, kDegPerRad, "deg");
  nlohmann::json metrics;
  metrics["reach"]["tests"] = trials.size();
  metrics["reach"]["target"] = protocols::reach_target_name(target);
  metrics["reach"]["stage2_gain"] = gain;
  metrics["reach"]["success_rate"] = trials.empty() ? 0.0 : double(successes) / trials.size();
  metrics["reach"]["joint_error_deg"] = {joint_rms[0] * kDegPerRad, joint_rms[1] * kDegPerRad};
  protocols::write_file_atomically(fs::path(o.out) / "reach.json", metrics.dump(2) + "\n");
  protocols::write_reach_trials_csv(fs::path(o.out) / "trials.csv", trials);
  return 0;
}

int run_hebbian_reproduce(const CommonOptions& o) {
  const HebbianExperimentConfig config = experiment_config(o);
  const rig::OutputFolder out_folder = prepare_out(o);
  StoppableRig rig(open_active_rig(o));  // Ctrl-C stops it (tools/eyehand/stop_on_signal.h)
  const auto result = protocols::run_hebbian_experiment(*rig, config, o.out, o.rig);
  rig->deactivate();
  const auto& m = result.metrics;
  std::printf("stage 1 RMSE (deg): HE %.3f / %.3f, uniform %.3f / %.3f\n", m["stage1"]["he"]["rmse_deg"][0].get<double>(),
              m["stage1"]["he"]["rmse_deg"][1].get<double>(), m["stage1"]["uniform"]["rmse_deg"][0].get<double>(),
              m["stage1"]["uniform"]["rmse_deg"][1].get<double>());
  std::printf("stage 2 RMSE (deg): HE %.3f / %.3f, uniform %.3f / %.3f\n", m["stage2"]["he"]["rmse_deg"][0].get<double>(),
              m["stage2"]["he"]["rmse_deg"][1].get<double>(), m["stage2"]["uniform"]["rmse_deg"][0].get<double>(),
              m["stage2"]["uniform"]["rmse_deg"][1].get<double>());
  std::printf("reaching: %.1f %% success over %d tests; %.2fx real time\n",
              100.0 * m["reach"]["success_rate"].get<double>(), m["reach"]["tests"].get<int>(),
              m["timing"]["realtime_factor"].get<double>());
  if (m.contains("reach_damped"))
    std::printf("reaching, damped step (ours, gain %.2f): %.1f %% success\n", m["reach_damped"]["stage2_gain"].get<double>(),
                100.0 * m["reach_damped"]["success_rate"].get<double>());
  std::printf("report: %s\n", (fs::path(o.out) / "report.md").c_str());
  return 0;
}

EYEHAND_REGISTER_COMMAND("train", "collect stage-1 and stage-2 training data on a rig and train the networks",
                         [](CLI::App& app) -> std::function<int()> {
                           auto o = std::make_shared<CommonOptions>();
                           add_hebbian_options(app, *o, "folder for the networks and their training samples");
                           add_network_options(app, *o);
                           add_training_options(app, *o);
                           add_serve_option(app, *o);
                           return [o] { return run_train(*o); };
                         });

EYEHAND_REGISTER_COMMAND("evaluate", "evaluate trained networks on fresh test data from a rig",
                         [](CLI::App& app) -> std::function<int()> {
                           auto o = std::make_shared<CommonOptions>();
                           auto networks = std::make_shared<std::string>();
                           add_hebbian_options(app, *o, "folder for evaluation.json");
                           app.add_option("--networks", *networks, "folder written by eyehand train or reproduce (complete: with its manifest.json)")->required()->check(CLI::ExistingDirectory);
                           add_serve_option(app, *o);
                           return [o, networks] { return run_evaluate(*o, *networks); };
                         });

EYEHAND_REGISTER_COMMAND("reach", "merged closed-loop reaching to random targets where the hand was",
                         [](CLI::App& app) -> std::function<int()> {
                           auto o = std::make_shared<CommonOptions>();
                           auto networks = std::make_shared<std::string>();
                           auto tests = std::make_shared<int>(0);
                           add_hebbian_options(app, *o, "folder for reach.json");
                           app.add_option("--networks", *networks, "folder written by eyehand train or reproduce (complete: with its manifest.json)")->required()->check(CLI::ExistingDirectory);
                           app.add_option("--tests", *tests, "number of targets (default: 100, quick: 10)")->check(positive_count());
                           add_serve_option(app, *o);
                           auto target = std::make_shared<protocols::ReachTarget>(protocols::ReachTarget::kAuto);
                           const std::map<std::string, protocols::ReachTarget> targets{
                               {"auto", protocols::ReachTarget::kAuto},
                               {"placed_led", protocols::ReachTarget::kPlacedLed},
                               {"remembered_hand", protocols::ReachTarget::kRememberedHand}};
                           app.add_option("--target", *target,
                                          "auto: the blue LED where the rig can place it, else remembered_hand (the "
                                          "head fixates the hand at the target posture and holds still; any rig)")
                               ->transform(CLI::CheckedTransformer(targets, CLI::ignore_case));
                           auto gain = std::make_shared<double>(1.0);
                           app.add_option("--stage2-gain", *gain,
                                          "fraction of stage 2's predicted change commanded per tick (1: the paper's "
                                          "whole step; reproduce's damped run chooses one)")
                               ->check(CLI::Range(1e-3, 1.0))
                               ->capture_default_str();
                           return [o, networks, tests, target, gain] {
                             return run_reach(*o, *networks, *tests, *target, *gain);
                           };
                         });

EYEHAND_REGISTER_COMMAND("reproduce", "run the first paper's experiments end to end and write a report",
                         [](CLI::App& app) -> std::function<int()> {
                           auto o = std::make_shared<CommonOptions>();
                           add_hebbian_options(app, *o, "folder for report.md, metrics.json, figures and data");
                           add_network_options(app, *o);
                           add_training_options(app, *o);
                           app.add_option("--tests", o->reach_tests, "reaching targets (default 100, quick 10)")->check(positive_count());
                           app.add_option("--context-neurons", o->context_neurons,
                                          "ours beside the paper's stage 2: a network that also sees the arm's posture "
                                          "at the origin, with this many neurons along each joint (default 2; 0: off)")
                               ->check(CLI::Range(0, 0) | CLI::Range(2, 40));
                           return [o] { return run_hebbian_reproduce(*o); };
                         });

}  // namespace
}  // namespace eyehand::cli
