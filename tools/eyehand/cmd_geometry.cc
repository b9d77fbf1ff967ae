// eyehand geometry: where should the head stand, and where should the arm hold the
// joints the experiments do not move? Measures stage 2 for a grid of candidates by exact
// kinematics (tools/protocols/geometry_search.h), then draws the best ones with the
// simulator's renderer to check that the hand LED is seen, unoccluded, in both eyes.
#include "model/home_posture.h"
#include "model/kinematics.h"
#include "model/core/units.h"
#include "rig/load.h"
#include "rig/output_folder.h"
#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"
#include "tools/protocols/draws.h"
#include "tools/protocols/geometry_report.h"
#include "tools/protocols/progress.h"
#include "tools/protocols/tracking.h"
#include "vision/led_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

namespace eyehand::cli {
namespace {

namespace fs = std::filesystem;
using protocols::GeometryCandidate;

struct GeometryArgs {
  std::string rig = default_rig_path();
  std::string out;
  bool force = false, quick = false, no_sweep = false;
  std::vector<double> head_x{0.2, 0.6, 1.0, 1.4, 1.8}, head_y{-1.0, -0.6, 0.2, 0.6, 1.0, 1.4, 1.8}, head_z{1.6, 2.0, 2.4};
  std::vector<std::string> hold{"arm_joint_5=0,90"};
  int jobs = 1, check = 3, check_frames = 40, validation_seeds = 3;
  std::uint64_t seed = 2;
};

// "arm_joint_5=0,90" -> (arm_joint_5, {0, pi/2}). Throws std::invalid_argument naming it.
std::pair<std::string, std::vector<double>> parse_hold(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("--hold '" + text + "': expected JOINT=DEG[,DEG...]");
  std::vector<double> angles;
  std::size_t start = eq + 1;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    std::size_t used = 0;
    double deg = NAN;
    try {
      deg = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty() || !std::isfinite(deg))
      throw std::invalid_argument("--hold '" + text + "': '" + item + "' is not an angle in degrees");
    angles.push_back(deg * kRadPerDeg);
    start = end + 1;
  }
  return {text.substr(0, eq), angles};
}

// Every combination of the --hold values: one candidate set of held joints each.
std::vector<protocols::HeldJoints> hold_sets(const std::vector<std::string>& holds) {
  std::vector<protocols::HeldJoints> sets{{}};
  for (const auto& text : holds) {
    const auto [name, angles] = parse_hold(text);
    std::vector<protocols::HeldJoints> next;
    for (const auto& set : sets)
      for (double a : angles) {
        next.push_back(set);
        next.back().emplace_back(name, a);
      }
    sets = std::move(next);
  }
  return sets;
}

// The rig's own head placement: its cyclopean centre at pan = tilt = 0 and its post's yaw.
GeometryCandidate own_geometry(const model::RobotModel& model, const std::string& post_joint, const std::string& optical_frame) {
  const model::Kinematics k(std::make_shared<model::RobotModel>(model));
  const auto poses = k.link_poses(Eigen::VectorXd::Zero(k.dof()));
  GeometryCandidate c;
  c.head = poses[model.link_index(optical_frame)].translation();
  const Eigen::Matrix3d r = poses[model.joint(post_joint).child_link].linear();
  c.yaw = std::atan2(r(1, 0), r(0, 0));
  return c;
}

protocols::VisibilityCheck check_in_renderer(const model::RobotModel& model, const rig::StereoSpec& spec,
                                             const protocols::GeometrySearchConfig& config,
                                             const protocols::GeometryResult& result, int index, int frames) {
  GeometryCandidate candidate = result.candidate;
  candidate.yaw = result.head_yaw;
  const protocols::GeometryPoses g = protocols::geometry_poses(model, spec, candidate, config, frames);
  auto placed = std::make_shared<model::RobotModel>(g.model);
  const model::Kinematics k(placed);
  render::Renderer renderer(*placed);
  const render::PinholeCamera camera(spec);
  const vision::LedDetector detector(protocols::experiment_hand_eye_config().detector);
  const int left = placed->link_index(config.left_frame), right = placed->link_index(config.right_frame);
  protocols::VisibilityCheck check;
  check.index = index;
  for (const protocols::GeometryPose& pose : g.poses) {
    const auto links = k.link_poses(pose.q);
    const render::StereoImages images = renderer.render_stereo(camera, links[left], links[right], links);
    const auto l = detector.detect_full(images.left, vision::Led::kRed);
    const auto r = detector.detect_full(images.right, vision::Led::kRed);
    ++check.frames;
    if (!l.seen || !r.seen) continue;
    const double error = std::max((l.pixel - pose.left).norm(), (r.pixel - pose.right).norm());
    if (error <= check.tolerance_px) ++check.seen;
    check.max_error_px = std::max(check.max_error_px, error);
  }
  return check;
}

int run_geometry(const GeometryArgs& a) {
  const std::vector<protocols::HeldJoints> holds = hold_sets(a.hold);  // a bad --hold costs nothing
  const rig::OutputFolder out_folder = rig::prepare_output_folder(a.out, a.force, "--out", {a.rig});
  auto rig = rig::open_rig(a.rig);
  if (!rig->has_stereo()) throw std::invalid_argument(a.rig + ": the geometry search needs a stereo camera");
  const rig::StereoSpec spec = rig->stereo().spec();
  const model::RobotModel model = *rig->model();

  protocols::GeometrySearchConfig config;
  // The rig's roles: its joints, and its home (the rig file's home: over the experiments'),
  // as in the hand-eye loop; the candidates' held joints replace it again.
  const protocols::RigRoles roles = protocols::resolve_roles(*rig);
  protocols::geometry_config_from_roles(config, roles, *rig);
  // Replicate k trains on seed + k and is scored on validation draw k of the seed: never on
  // a test set (reproduce's stage-2 test sets are test draws, tools/protocols/draws.h).
  config.train.seed = a.seed;
  config.validation = config.train;
  config.validation.origins = std::max(3, config.train.origins / 4);  // as many as a test set has
  for (int k = 0; k < a.validation_seeds; ++k) config.validation_seeds.push_back(protocols::validation_seed(a.seed, k));
  config.network.seed = a.seed + 1;
  config.sweep_options.seed = a.seed + 2;
  config.sweep = !a.no_sweep;
  config.jobs = a.jobs;
  // Candidates already run --jobs at once: with more than one, each sweep stays on its
  // thread rather than multiplying threads past the cores.
  if (a.jobs > 1) config.sweep_options.threads = 1;
  if (a.quick) {
    config.train.origins = 15;
    config.validation.origins = 4;
    config.sweep_options.grid.sigma = {0.035, 0.05, 0.075};
    config.sweep_options.grid.eta = {0.01, 0.1};
    config.sweep_options.grid.training_weight = {10.0};
  }
  config.candidates.push_back(own_geometry(model, config.head_mount, config.optical_frame));
  for (const auto& held : holds)
    for (double x : a.head_x)
      for (double y : a.head_y)
        for (double z : a.head_z) config.candidates.push_back({Eigen::Vector3d(x, y, z), NAN, held});
  config.validate();

  std::optional<protocols::ProgressBar> bar;
  bar.emplace("geometry: candidates", static_cast<long>(config.candidates.size()));
  const auto results = protocols::search_geometry(model, spec, config, [&bar](long done, long) { bar->update(done); });
  bar->finish();

  // The rig's own geometry, then candidates in the rule's order (the pick, the rest of the
  // tied, the others by mean score) until --check of them pass the renderer's check (at
  // most four times as many tried).
  std::vector<protocols::VisibilityCheck> checks;
  const auto order = protocols::rank_geometries(results);
  const protocols::GeometryChoice choice = protocols::choose_geometry(results);
  if (a.check > 0) {
    checks.push_back(check_in_renderer(model, spec, config, results[0], 0, a.check_frames));
    int passed = 0, tried = 0;
    for (int i : choice.preference) {
      if (passed >= a.check || tried >= 4 * a.check) break;
      if (i == 0) {
        passed += checks.front().passed() ? 1 : 0;
        continue;
      }
      checks.push_back(check_in_renderer(model, spec, config, results[i], i, a.check_frames));
      ++tried;
      passed += checks.back().passed() ? 1 : 0;
    }
  }
  protocols::write_geometry_report(a.out, config, results, checks);
  auto line = [&](const char* label, int i) {
    const auto& r = results[i];
    std::printf("%-10s %s (#%d): floor %.2f / %.2f deg, network %.2f / %.2f deg, wrong direction %.1f / %.1f %%, "
                "vs paper %.3f +- %.3f (worst seed %.3f)%s%s\n", label,
                r.candidate.label().c_str(), i, r.floor[0] * kDegPerRad, r.floor[1] * kDegPerRad, r.rmse[0] * kDegPerRad, r.rmse[1] * kDegPerRad,
                100 * r.wrong_direction[0], 100 * r.wrong_direction[1], protocols::paper_ratio(r), protocols::score_sd(r),
                protocols::worst_score(r), r.usable() ? "" : "; unusable: ", r.problem.c_str());
  };
  std::printf("scored on %d validation seeds; rule: %s\n", config.replicates(), protocols::kGeometryTieRule);
  line("this rig", 0);
  line("best", order.front());
  if (choice.picked >= 0) {
    std::printf("%zu tied (mean score <= %.3f):", choice.tied.size(), choice.tie_limit);
    for (int i : choice.tied) std::printf(" #%d", i);
    std::printf("\n");
    line("rule pick", choice.picked);
  }
  for (const auto& c : checks)
    std::printf("renderer check #%d: LED found in both eyes in %d of %d frames (largest error %.2f px)\n", c.index, c.seen,
                c.frames, c.max_error_px);
  const int chosen = protocols::chosen_geometry(choice, checks);
  if (chosen >= 0) line("chosen", chosen);
  std::printf("report: %s\n", (fs::path(a.out) / "summary.md").c_str());
  return 0;
}

EYEHAND_REGISTER_COMMAND(
    "geometry", "Search head placements and held arm postures for the best stage 2 (exact kinematics), check the best in the renderer",
    [](CLI::App& app) -> std::function<int()> {
      auto a = std::make_shared<GeometryArgs>();
      app.add_option("--rig", a->rig, "rig description (YAML) whose robot and stereo camera are searched")->capture_default_str();
      app.add_option("--out", a->out, "folder for summary.md, candidates.csv, geometry.png, metrics.json")->required();
      add_force_flag(app, a->force);
      app.add_option("--head-x", a->head_x, "head positions to try, world x (m)")->delimiter(',')->capture_default_str();
      app.add_option("--head-y", a->head_y, "head positions to try, world y (m)")->delimiter(',')->capture_default_str();
      app.add_option("--head-z", a->head_z, "head heights to try: the cameras' centre, world z (m)")->delimiter(',')->capture_default_str();
      app.add_option("--hold", a->hold, "JOINT=DEG[,DEG...]: arm joints to hold at each of these angles instead of home "
                                        "(repeatable; every combination is tried)")->capture_default_str();
      app.add_option("--jobs", a->jobs, "candidates measured at once")->check(integer_in(1, 64))->capture_default_str();
      app.add_option("--check", a->check, "best candidates drawn in the renderer (besides this rig)")
          ->check(integer_in(0, 100))->capture_default_str();
      app.add_option("--check-frames", a->check_frames, "frames drawn per checked candidate")
          ->check(integer_in(1, 10000))->capture_default_str();
      app.add_option("--seed", a->seed, "training seed of the first replicate (replicate k: seed + k) and the run seed the "
                                        "validation draws derive from")->capture_default_str()->check(seed_value());
      app.add_option("--validation-seeds", a->validation_seeds,
                     "validation draws each candidate is scored on (one training replicate each); the choice among "
                     "candidates within their noise follows the report's rule")
          ->check(integer_in(1, 100))->capture_default_str();
      app.add_flag("--quick", a->quick, "15 training origins and a small sweep: seconds per candidate instead of more");
      app.add_flag("--no-sweep", a->no_sweep, "the network's default sigma, eta and C instead of the training-data sweep");
      return [a] { return run_geometry(*a); };
    });

}  // namespace
}  // namespace eyehand::cli
