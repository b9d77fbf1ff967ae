// Simulated steps per second of the rig under joint position control: eyehand's Bullet
// world and MuJoCo 2.2.2 on the same URDF, same time step, same PD gains, in one
// process; prints both medians and the ratio (ours / MuJoCo).
//
// MuJoCo side: the URDF with <mujoco><compiler discardvisual="true" .../></mujoco>
// injected (physics needs no visuals, and MuJoCo cannot read COLLADA). Its PD: the
// stiffness term and gravity/bias compensation as qfrc_applied (clamped to the URDF
// effort), the damping term plus the URDF damping as dof_damping, which MuJoCo's Euler
// integrator treats implicitly: the counterpart of our implicit (stable) PD.
// No armature is added on either side.
//
// Collisions: both sides use the URDF's collision primitives and compute the same pairs:
// MuJoCo's model gets a <contact><exclude> for every pair of bodies eyehand's collision
// filter drops (PhysicsWorld::collides: parent and grandparent links), on top of its
// own parent-child rule; the arm collides with the table, column and posts on both.
#include "sim/physics_world.h"
#include "sim/position_servo.h"
#include "model/robot_model.h"

#include <benchmark/benchmark.h>

#ifdef EYEHAND_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {
namespace fs = std::filesystem;
using eyehand::sim::PhysicsWorld;

const std::string kRig = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";

struct Setup {
  std::shared_ptr<const eyehand::model::RobotModel> robot =
      std::make_shared<const eyehand::model::RobotModel>(eyehand::model::load_urdf(kRig));
  const eyehand::model::RobotModel& model = *robot;
  eyehand::sim::PhysicsOptions options;
};
Setup& setup() {
  static Setup s;
  return s;
}

// Targets: slow sinusoids inside the limits, changed once per 40 ms tick.
Eigen::VectorXd targets_at(const eyehand::model::RobotModel& model, double t) {
  const auto movable = model.movable_joints();
  Eigen::VectorXd q(static_cast<int>(movable.size()));
  for (std::size_t i = 0; i < movable.size(); ++i) {
    const auto& j = model.joints[movable[i]];
    const double lo = std::isfinite(j.lower) ? j.lower : -1.0, hi = std::isfinite(j.upper) ? j.upper : 1.0;
    q[i] = 0.5 * (lo + hi) + 0.3 * 0.5 * (hi - lo) * std::sin(0.5 * t + static_cast<double>(i));
  }
  return q;
}

void BM_EyehandBullet(benchmark::State& state) {
  PhysicsWorld world(setup().robot, setup().options);
  eyehand::sim::PositionServo servo(world);
  const int substeps = setup().options.substeps_per_tick;
  long long k = 0;
  for (auto _ : state) {
    if (k++ % substeps == 0) servo.set_targets(targets_at(setup().model, world.time()));
    eyehand::sim::step(world, servo);
  }
  benchmark::DoNotOptimize(world.joint_state().position.data());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EyehandBullet)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

#ifdef EYEHAND_HAVE_MUJOCO
std::string mujoco_urdf_copy() {
  std::ifstream in(kRig);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string xml = buffer.str();
  const auto robot = xml.find("<robot");
  const auto close = xml.find('>', robot);
  const std::string mesh_dir = fs::path(kRig).parent_path().string() + "/../meshes";
  xml.insert(close + 1, "\n<mujoco><compiler meshdir=\"" + mesh_dir +
                            "\" balanceinertia=\"true\" discardvisual=\"true\"/></mujoco>\n");
  const fs::path out = fs::temp_directory_path() / ("eyehand_bench_" + std::to_string(getpid()) + ".urdf");
  std::ofstream(out) << xml;
  return out.string();
}

// The URDF model saved as MJCF with eyehand's dropped collision pairs excluded.
mjModel* load_mujoco_model(std::string& error_out) {
  const std::string urdf = mujoco_urdf_copy();
  char error[1000] = "";
  mjModel* first = mj_loadXML(urdf.c_str(), nullptr, error, sizeof error);
  fs::remove(urdf);
  if (!first) {
    error_out = error;
    return nullptr;
  }
  const fs::path mjcf = fs::temp_directory_path() / ("eyehand_bench_" + std::to_string(getpid()) + ".xml");
  const bool saved = mj_saveLastXML(mjcf.c_str(), first, error, sizeof error);
  if (!saved) {
    error_out = error;
    mj_deleteModel(first);
    return nullptr;
  }
  const auto& model = setup().model;
  PhysicsWorld world(setup().robot, setup().options);
  std::string excludes = "<contact>\n";
  for (int a = 0; a < first->nbody; ++a) {
    for (int b = a + 1; b < first->nbody; ++b) {
      const char* na = mj_id2name(first, mjOBJ_BODY, a);
      const char* nb = mj_id2name(first, mjOBJ_BODY, b);
      if (!na || !nb || !model.has_link(na) || !model.has_link(nb)) continue;
      if (!world.collides(model.link_index(na), model.link_index(nb))) {
        excludes += "  <exclude body1=\"" + std::string(na) + "\" body2=\"" + nb + "\"/>\n";
      }
    }
  }
  excludes += "</contact>\n";
  mj_deleteModel(first);
  std::ifstream in(mjcf);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string xml = buffer.str();
  xml.insert(xml.rfind("</mujoco>"), excludes);
  std::ofstream(mjcf) << xml;
  mjModel* m = mj_loadXML(mjcf.c_str(), nullptr, error, sizeof error);
  fs::remove(mjcf);
  if (!m) error_out = error;
  return m;
}

void BM_MuJoCo(benchmark::State& state) {
  std::string error;
  mjModel* m = load_mujoco_model(error);
  if (!m) {
    state.SkipWithError(("MuJoCo cannot load the rig: " + std::string(error)).c_str());
    return;
  }
  mjData* d = mj_makeData(m);
  const auto& model = setup().model;
  const auto movable = model.movable_joints();
  PhysicsWorld gains_source(setup().robot, setup().options);  // the same gains as ours
  const eyehand::sim::PositionServo servo(gains_source);
  const Eigen::VectorXd kp = servo.position_gains(), kd = servo.velocity_gains();
  m->opt.timestep = setup().options.time_step;
  std::vector<int> qadr, dadr;
  for (std::size_t i = 0; i < movable.size(); ++i) {
    const int id = mj_name2id(m, mjOBJ_JOINT, model.joints[movable[i]].name.c_str());
    if (id < 0) {
      state.SkipWithError(("MuJoCo model lacks joint " + model.joints[movable[i]].name).c_str());
      mj_deleteData(d);
      mj_deleteModel(m);
      return;
    }
    qadr.push_back(m->jnt_qposadr[id]);
    dadr.push_back(m->jnt_dofadr[id]);
    m->dof_damping[dadr.back()] = kd[static_cast<int>(i)] + model.joints[movable[i]].damping;
  }
  const int substeps = setup().options.substeps_per_tick;
  Eigen::VectorXd target = targets_at(model, 0.0);
  long long k = 0;
  for (auto _ : state) {
    if (k++ % substeps == 0) target = targets_at(model, d->time);
    for (std::size_t i = 0; i < movable.size(); ++i) {
      const double effort = model.joints[movable[i]].effort > 0 ? model.joints[movable[i]].effort : 1e30;
      const double tau = kp[static_cast<int>(i)] * (target[static_cast<int>(i)] - d->qpos[qadr[i]]) + d->qfrc_bias[dadr[i]];
      d->qfrc_applied[dadr[i]] = std::clamp(tau, -effort, effort);
    }
    mj_step(m, d);
  }
  benchmark::DoNotOptimize(d->qpos[0]);
  state.counters["excluded_pairs"] = m->nexclude;
  state.SetItemsProcessed(state.iterations());
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_MuJoCo)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
#endif

// Collects the median items/s of every benchmark for the ratio line.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
      if (!median && !single) continue;
      auto it = run.counters.find("items_per_second");
      if (it != run.counters.end()) rates[run.run_name.function_name] = it->second.value;
    }
  }
  std::map<std::string, double> rates;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args(argv, argv + argc);
  bool has_repetitions = false;
  for (int i = 1; i < argc; ++i) has_repetitions |= std::string(argv[i]).rfind("--benchmark_repetitions", 0) == 0;
  std::string repetitions = "--benchmark_repetitions=5";
  if (!has_repetitions) args.push_back(repetitions.data());
  // Repetitions of both sides interleaved, so that a change in machine load hits both.
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  bool has_interleave = false;
  for (int i = 1; i < argc; ++i) has_interleave |= std::string(argv[i]).rfind("--benchmark_enable_random_interleaving", 0) == 0;
  if (!has_interleave) args.push_back(interleave.data());
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto ours = reporter.rates.find("BM_EyehandBullet"), peer = reporter.rates.find("BM_MuJoCo");
  if (ours != reporter.rates.end()) std::printf("\neyehand (Bullet): %.0f steps/s (median)\n", ours->second);
  if (peer != reporter.rates.end()) std::printf("MuJoCo 2.2.2:     %.0f steps/s (median)\n", peer->second);
  if (ours != reporter.rates.end() && peer != reporter.rates.end()) {
    std::printf("ratio ours / MuJoCo: %.2fx\n", ours->second / peer->second);
  }
  benchmark::Shutdown();
  return 0;
}
