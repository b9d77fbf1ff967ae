// The second paper's experiment, pointing without depth: eyehand pointing collect / reproduce.
#include "model/core/number_text.h"
#include "rig/load.h"
#include "rig/output_folder.h"
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"
#include "tools/eyehand/stop_on_signal.h"
#include "model/core/number_text.h"
#include "tools/protocols/experiment_roles.h"
#include "tools/protocols/pointing_data.h"
#include "tools/protocols/pointing_experiment.h"
#include "tools/protocols/pointing_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

namespace eyehand::cli {
namespace {

namespace fs = std::filesystem;

struct PointingOptions {
  std::string rig = default_rig_path();
  std::string out;
  std::string data;  // reproduce: an existing data set instead of collecting
  int samples = 491;
  std::uint64_t seed = 1;
  bool quick = false;
  bool fixate_each = false;
  double detection_noise_px = 0.0;
  bool teacher_own_detection = false;
  std::string ball = "auto";  // auto, placed, presented
  bool force = false;
  std::optional<int> restarts;
  std::string command_line;
};

// The teacher on the rig's robot, at its base pose and with its fixed joints (where it
// stands the head): the kinematics of the teacher and the metrics must be those of the
// robot the rig drives; its joints and lengths are the rig's roles (experiments.pointing).
protocols::PointingTeacher rig_teacher(const std::string& rig_arg) {
  const rig::RigConfig config = rig::rig_config_for(rig_arg);
  auto robot = std::make_shared<const model::RobotModel>(rig::load_model(config, false));
  return protocols::PointingTeacher(robot, protocols::pointing_teacher_config(config, *robot));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

protocols::PointingDataset collect_and_write(const PointingOptions& o, const protocols::PointingTeacher& teacher, const fs::path& dir) {
  protocols::PointingCollectionConfig config;
  config.samples = o.samples;
  // The paper's proportion, 100 of 491.
  config.test_samples = std::max(1, static_cast<int>(std::lround(o.samples * 100.0 / 491.0)));
  config.seed = o.seed;
  config.fixate_each_ball = o.fixate_each;
  config.detection_noise_px = o.detection_noise_px;
  config.teacher_own_detection = o.teacher_own_detection;
  config.ball_source = o.ball == "placed"      ? protocols::BallSource::kPlaced
                       : o.ball == "presented" ? protocols::BallSource::kPresented
                                               : protocols::BallSource::kAuto;
  // Presented balls: the operator is told when to show the next one (on a terminal only).
  if (isatty(STDERR_FILENO)) {
    config.ask_for_ball = [samples = o.samples](int n) {
      if (n < 0)
        std::fprintf(stderr, "\npointing: show the ball at the centre of the cube and hold it still\n");
      else
        std::fprintf(stderr, "\npointing: ball %d of %d: show it at a new place in the cube and hold it still\n", n + 1,
                     samples);
    };
  }
  config.validate();  // before the rig starts: a refused setting costs no renderer
  StoppableRig rig(open_moving_rig(o.rig, o.seed));  // Ctrl-C stops it
  config.cube = protocols::rig_ball_cube(rig->config());  // the parser has checked it
  rig->activate();
  protocols::PointingDataset data = protocols::collect_pointing_data(*rig, teacher, config, true);
  rig->deactivate();
  nlohmann::ordered_json manifest;
  manifest["experiment"] = "pointing without depth (SPEC 5)";
  manifest["rig"] = o.rig;
  manifest["urdf"] = teacher.model().source_file.string();
  manifest["seed"] = o.seed;
  manifest["backends"] = nlohmann::ordered_json::parse(rig->backend_info_json());
  protocols::write_pointing_data(dir, data, manifest);
  return data;
}

int run_collect(const PointingOptions& o) {
  const rig::OutputFolder out_folder = rig::prepare_output_folder(o.out, o.force, "--out", {o.rig});  // a data set is never overwritten silently
  const auto t0 = std::chrono::steady_clock::now();
  const protocols::PointingTeacher teacher = rig_teacher(o.rig);
  const protocols::PointingDataset data = collect_and_write(o, teacher, o.out);
  std::printf("pointing: %d samples (%zu train, %zu test) in %s, %.1f s\n", data.size(), data.train_rows().size(),
              data.test_rows().size(), o.out.c_str(), seconds_since(t0));
  return 0;
}

int run_pointing_reproduce(const PointingOptions& o) {
  const rig::OutputFolder out_folder = rig::prepare_output_folder(o.out, o.force, "--out", {o.rig, o.data});
  const auto t0 = std::chrono::steady_clock::now();
  const protocols::PointingTeacher teacher = rig_teacher(o.rig);
  const fs::path out(o.out);
  fs::create_directories(out);
  protocols::PointingDataset data;
  fs::path data_dir;
  double collect_s = 0;
  if (!o.data.empty()) {
    data_dir = o.data;
    data = protocols::read_pointing_data(data_dir);
  } else {
    data_dir = out / "data";
    data = collect_and_write(o, teacher, data_dir);
    collect_s = seconds_since(t0);
  }
  protocols::PointingExperimentConfig config =
      o.quick ? protocols::PointingExperimentConfig::quick() : protocols::PointingExperimentConfig::full();
  if (o.restarts) config.restarts = *o.restarts;
  config.seed = o.seed;
  const auto t1 = std::chrono::steady_clock::now();
  const protocols::PointingResults results = protocols::run_pointing_experiment(data, teacher, config);
  nlohmann::ordered_json run;
  run["command"] = o.command_line;
  run["rig"] = o.rig;
  run["data_dir"] = data_dir.string();
  run["seed"] = o.seed;
  if (const auto radius = rig::rig_config_for(o.rig).experiment_roles().target_radius) run["ball_radius_m"] = *radius;
  run["restarts"] = config.restarts;
  run["quick"] = o.quick;
  run["collect_s"] = collect_s;
  run["train_s"] = seconds_since(t1);
  run["wall_s"] = seconds_since(t0);
  protocols::write_pointing_report(out, data, teacher, results, run);
  const auto& m = results.metrics;
  std::printf("%-8s %10s %10s %10s %10s  (test, cm)\n", "", "hand", "hand var", "pointing", "point var");
  for (const char* name : {"mlp", "elm", "src", "hebbian"}) {
    const auto& t = m["table1"][name]["test"];
    std::printf("%-8s %10.3f %10.3f %10.3f %10.3f\n", name, t["hand"]["mean"].get<double>(), t["hand"]["var"].get<double>(),
                t["pointing"]["mean"].get<double>(), t["pointing"]["var"].get<double>());
  }
  for (const auto& [input, outputs] : m["table2"].items())
    for (const auto& [output, splits] : outputs.items())
      std::printf("src %s -> %s: test %.3f cm (var %.3f)\n", input.c_str(), output.c_str(),
                  splits["test"]["mean"].get<double>(), splits["test"]["var"].get<double>());
  std::printf("report: %s (%.1f s)\n", (out / "report.md").c_str(), seconds_since(t0));
  return 0;
}

void add_pointing_options(CLI::App& app, PointingOptions& o) {
  app.add_option("--rig", o.rig, "rig description (YAML) or URDF of a simulated rig")->capture_default_str();
  add_release_flag(app);
  app.add_option("--out", o.out, "output folder")->required();
  add_force_flag(app, o.force);
  app.add_option("--seed", o.seed, "seeds the rig, the ball positions, the split and the learners")->capture_default_str()->check(seed_value());
  app.add_flag("--fixate-each", o.fixate_each,
               "the head fixates every ball before its pixels are read (default: it holds the cube-centre fixation)");
  app.add_option("--detection-noise", o.detection_noise_px,
                 "Gaussian error (px, standard deviation) added to each sample's detected pixels before the teacher "
                 "triangulates them")
      ->check(number_in(0, 100, "px"))
      ->capture_default_str();
  app.add_flag("--teacher-own-detection", o.teacher_own_detection,
               "the teacher triangulates a detection of its own, with an independent error of --detection-noise "
               "(default: the recorded pixels)");
  app.add_option("--ball", o.ball,
                 "placed: the simulator puts the ball (needs a target placer and ground truth); presented: someone "
                 "shows it and only cameras and joint states are used; auto: placed where the rig can")
      ->check(CLI::IsMember({"auto", "placed", "presented"}))
      ->capture_default_str();
}

EYEHAND_REGISTER_COMMAND(
    "pointing", "the second paper: pointing without depth (collect data, reproduce its tables)", [](CLI::App& app) {
      auto o = std::make_shared<PointingOptions>();
      app.require_subcommand(1);
      CLI::App* c = app.add_subcommand("collect", "show the ball in the cube, record pixels, teacher IK postures and hands");
      add_pointing_options(*c, *o);
      c->add_option("--samples", o->samples, "number of samples (100 in 491 of them are the test set)")->capture_default_str()->check(positive_count());
      CLI::App* r = app.add_subcommand("reproduce", "collect (or read --data), train MLP, ELM, SRC and Hebbian, write the report");
      add_pointing_options(*r, *o);
      r->add_option("--samples", o->samples, "number of samples to collect (100 in 491 of them are the test set)")
          ->capture_default_str()
          ->check(positive_count());
      r->add_flag("--quick", o->quick, "5 restarts per learner instead of the paper's 50");
      r->add_option("--restarts", o->restarts, "restarts per learner (overrides --quick)")->check(positive_count());
      r->add_option("--data", o->data, "a data set written by `eyehand pointing collect` (skips collection)")
          ->excludes(r->get_option("--samples"))
          ->excludes(r->get_option("--fixate-each"))
          ->excludes(r->get_option("--detection-noise"))
          ->excludes(r->get_option("--teacher-own-detection"));
      return [o, c, r] {
        o->command_line = std::string("eyehand pointing ") + (c->parsed() ? "collect" : "reproduce") + " --rig " + o->rig +
                          " --out " + o->out + " --seed " + std::to_string(o->seed);
        if (c->parsed()) return run_collect(*o);
        if (o->fixate_each) o->command_line += " --fixate-each";
        if (o->detection_noise_px > 0) o->command_line += " --detection-noise " + exact_number(o->detection_noise_px);
        if (o->teacher_own_detection) o->command_line += " --teacher-own-detection";
        if (o->ball != "auto") o->command_line += " --ball " + o->ball;
        if (r->count("--samples")) o->command_line += " --samples " + std::to_string(o->samples);
        if (o->quick) o->command_line += " --quick";
        if (o->restarts) o->command_line += " --restarts " + std::to_string(*o->restarts);
        if (!o->data.empty()) o->command_line += " --data " + o->data;
        return run_pointing_reproduce(*o);
      };
    });

}  // namespace
}  // namespace eyehand::cli
