// eyehand sim [--rig FILE] --seconds S --out DIR [--seed N]: a scripted smooth joint
// trajectory on the simulated rig, written as time-stamped joint states. A physics
// tool: it drives the rig's URDF in PhysicsWorld directly with the rig's physics settings
// (backends: sim: physics:), not through the rig's backends, and renders nothing.
#include "sim/physics_world.h"
#include "sim/position_servo.h"
#include "rig/backend_contexts.h"
#include "rig/backends/sim/base_placement.h"
#include "rig/backends/sim/physics_settings.h"
#include "rig/load.h"
#include "rig/rig_config.h"
#include "model/robot_model.h"
#include "model/core/atomic_file.h"
#include "rig/output_folder.h"
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace eyehand::cli {
namespace {
namespace fs = std::filesystem;

// The robot of a rig argument (a rig YAML, a bare URDF or a recording, as every command
// takes it): the URDF its simulated backend loads.
struct Sinusoid {
  double centre, amplitude, frequency_hz, phase;
};

// One sinusoid per movable joint inside its limits (continuous joints: +-1 rad),
// amplitude and frequency drawn from the seed.
std::vector<Sinusoid> script(const model::RobotModel& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Sinusoid> out;
  for (int j : model.movable_joints()) {
    const auto& joint = model.joints[j];
    double lo = std::isfinite(joint.lower) ? joint.lower : -1.0;
    double hi = std::isfinite(joint.upper) ? joint.upper : 1.0;
    const double centre = 0.5 * (lo + hi);
    const double half = 0.5 * (hi - lo);
    out.push_back({centre, half * (0.2 + 0.4 * unit(rng)), 0.1 + 0.3 * unit(rng), 2 * M_PI * unit(rng)});
  }
  return out;
}

int run_sim(const std::string& rig, double seconds, const std::string& out_dir, std::uint64_t seed, bool force) {
  if (!(seconds > 0 && seconds <= kMaxSeconds)) {
    throw std::invalid_argument("--seconds " + std::to_string(seconds) + ": expected seconds in (0, 1e+06] s");
  }
  const eyehand::rig::OutputFolder out_folder = eyehand::rig::prepare_output_folder(out_dir, force, "--out", {rig});
  const rig::RigConfig config = rig::rig_config_for(rig);
  const auto robot = std::make_shared<const model::RobotModel>(rig::load_model(config));
  const model::RobotModel& model = *robot;
  const rig::simb::PhysicsSettings settings =
      rig::simb::read_physics_settings(rig::make_backend_context(config, "sim"));
  const auto waves = script(model, seed);
  const auto movable = model.movable_joints();

  eyehand::AtomicFileStream csv(fs::path(out_dir) / "joint_states.csv");
  csv << "stamp";
  for (const char* what : {"position", "velocity", "effort"}) {
    for (int j : movable) csv << "," << model.joints[j].name << "." << what;
  }
  csv << "\n";

  auto targets_at = [&](double t) {
    Eigen::VectorXd q(static_cast<int>(waves.size()));
    for (std::size_t i = 0; i < waves.size(); ++i) {
      // Start at the centre and blend in over the first second so the motion is smooth.
      const double ramp = std::min(1.0, t);
      q[i] = waves[i].centre + ramp * waves[i].amplitude * std::sin(2 * M_PI * waves[i].frequency_hz * t + waves[i].phase);
    }
    return q;
  };
  // The rig's base as the backend places it (base: auto stands it on the floor).
  std::vector<std::string> notes;
  const std::unique_ptr<sim::PhysicsWorld> placed =
      rig::simb::make_placed_world(robot, settings.physics, config.base_mode, targets_at(0.0), notes);
  sim::PhysicsWorld& world = *placed;
  sim::PositionServo servo(world, settings.servo);
  world.check_initial_pose();
  notes.insert(notes.end(), world.warnings().begin(), world.warnings().end());
  for (const std::string& warning : notes) {
    std::fprintf(stderr, "warning: %s: %s\n", model.source_file.c_str(), warning.c_str());
  }
  servo.hold(targets_at(0.0));
  const int ticks = static_cast<int>(std::ceil(seconds / world.options().tick() - 1e-9));
  const bool progress = isatty(2);
  char line[64];
  for (int k = 0; k < ticks; ++k) {
    servo.set_targets(targets_at(world.time()));
    sim::step_tick(world, servo);
    const sim::JointState s = world.joint_state();
    std::snprintf(line, sizeof line, "%.3f", s.stamp);
    csv << line;
    for (const Eigen::VectorXd* v : {&s.position, &s.velocity, &s.effort}) {
      for (int i = 0; i < v->size(); ++i) {
        std::snprintf(line, sizeof line, ",%.9g", (*v)[i]);
        csv << line;
      }
    }
    csv << "\n";
    if (progress && (k % 25 == 0 || k + 1 == ticks)) std::fprintf(stderr, "\rsim %.1f / %.1f s", s.stamp, seconds);
  }
  if (progress) std::fprintf(stderr, "\n");
  csv.commit();
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND("sim",
                         "run a scripted joint trajectory on the rig's URDF in the physics engine directly "
                         "(the rig's physics settings, no rig backends, no rendering), write joint states as CSV",
                         [](CLI::App& app) -> std::function<int()> {
                           auto rig = std::make_shared<std::string>(default_rig_path());
                           auto seconds = std::make_shared<double>(5.0);
                           auto out = std::make_shared<std::string>();
                           auto seed = std::make_shared<std::uint64_t>(1);
                           auto force = std::make_shared<bool>(false);
                           app.add_option("--rig", *rig,
                                          "rig description (YAML; its sim backend's URDF is simulated), a URDF, or a recording")
                               ->capture_default_str();
                           app.add_option("--seconds", *seconds, "simulated seconds")->required()->check(seconds_up_to(kMaxSeconds));
                           app.add_option("--out", *out, "output folder")->required();
                           add_force_flag(app, *force);
                           app.add_option("--seed", *seed, "seed of the scripted trajectory")->check(seed_value());
                           return [=] { return run_sim(*rig, *seconds, *out, *seed, *force); };
                         });

}  // namespace eyehand::cli
