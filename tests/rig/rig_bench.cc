// Rig loop throughput: ticks per second of step() + observe() on each backend, with
// and without rendering (items_per_second is ticks per second); and the tick's own
// scene rendered alone, so that a tick compares with render + physics like for like.
#include "model/robot_model.h"
#include "rig/load.h"
#include "rig/rig.h"
#include "sim/render/render_device.h"
#include "sim/render/render_info.h"
#include "sim/render/renderer.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

using namespace eyehand::rig;
namespace model = eyehand::model;
namespace render = eyehand::render;

std::string sim_yaml(int width, int height) {
  const double f = 686.2 * width / 640.0;
  return std::string("name: bench\nbackends:\n  sim:\n    urdf: \"") + EYEHAND_ASSETS_DIR +
         "/urdf/eyehand_rig.urdf\"\ncomponents:\n  arm: {backend: sim}\n  head: {backend: sim}\n"
         "  gripper: {backend: sim}\n  stereo: {backend: sim, width: " + std::to_string(width) + ", height: " +
         std::to_string(height) + ", fx: " + std::to_string(f) + ", fy: " + std::to_string(f) + "}\n";
}

std::string mock_yaml() {
  return "name: bench\ncomponents:\n  arm: {backend: mock}\n  head: {backend: mock}\n"
         "  gripper: {backend: mock}\n  stereo: {backend: mock}\n";
}

// The loop a protocol runs: write the arm, step, observe (observe=false: no frames);
// with `regions`, each observe asks the camera for two 107 px windows at the image
// centre (what the hand-eye loop asks for while it tracks the hand LED).
void run(benchmark::State& state, const std::string& yaml, bool observe, bool regions = false) {
  Rig rig(parse_rig_config(yaml, "bench", "."));
  rig.activate();
  Observation obs;
  std::vector<double> q = rig.arm().last_command();
  const std::vector<double> home = q;
  for (auto _ : state) {
    q[1] = home[1] + 0.2 * std::sin(0.05 * static_cast<double>(rig.tick()));
    (void)rig.arm().write(JointCommand::position(q));
    if (!rig.step()) state.SkipWithError("step failed");
    if (observe) {
      if (regions) {
        const cv::Rect window(320 - 53, 240 - 53, 107, 107);
        rig.stereo().request_regions(window, window);
      }
      (void)rig.observe(obs);
      benchmark::DoNotOptimize(obs.frame.left.data);
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// The stereo pair a 640x480 tick draws, drawn alone: the rig after a few ticks of the
// loop above, every link where the simulator has it (its ground truth), rendered by a
// renderer of the same URDF with the camera's intrinsics. Physics only plus this is
// what a tick would cost with nothing else in it.
void BM_SimRenderTickScene640(benchmark::State& state) {
  Rig rig(parse_rig_config(sim_yaml(640, 480), "bench", "."));
  rig.activate();
  for (int k = 0; k < 5; ++k) (void)rig.step();
  const model::RobotModel model = model::load_urdf(std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf");
  GroundTruth* truth = rig.ground_truth();
  std::vector<Eigen::Isometry3d> links(model.links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!truth->link_pose(model.links[i].name, links[i])) state.SkipWithError("no ground truth of a link");
  }
  Eigen::Isometry3d left, right;
  if (!truth->link_pose(truth->left_camera_frame(), left) || !truth->link_pose(truth->right_camera_frame(), right)) {
    state.SkipWithError("no optical frames");
  }
  render::PinholeCamera camera;
  camera.fx = camera.fy = 686.2;
  camera.cx = (camera.width - 1) / 2.0;
  camera.cy = (camera.height - 1) / 2.0;
  render::Renderer renderer(model);
  for (auto _ : state) {
    const render::StereoImages pair = renderer.render_stereo(camera, left, right, links);
    benchmark::DoNotOptimize(pair.left.data);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_MockTickObserve640(benchmark::State& s) { run(s, mock_yaml(), true); }
BENCHMARK(BM_MockTickObserve640)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SimTickPhysicsOnly(benchmark::State& s) { run(s, sim_yaml(640, 480), false); }
void BM_SimTickObserve640(benchmark::State& s) { run(s, sim_yaml(640, 480), true); }
void BM_SimTickObserve320(benchmark::State& s) { run(s, sim_yaml(320, 240), true); }
void BM_SimTickObserve640Regions(benchmark::State& s) { run(s, sim_yaml(640, 480), true, true); }
// Real time: the renderer's work runs on llvmpipe's threads, not this one.
BENCHMARK(BM_SimTickPhysicsOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SimTickObserve640)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SimTickObserve320)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SimTickObserve640Regions)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SimRenderTickScene640)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

// --render-device=auto|software|N (or EYEHAND_RENDER_DEVICE) picks the EGL device; the
// context line names the one that rendered.
int main(int argc, char** argv) {
  std::vector<char*> args;
  const std::string flag = "--render-device=";
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], flag.c_str(), flag.size()) == 0) ::setenv(render::kRenderDeviceVariable, argv[i] + flag.size(), 1);
    else args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  const auto info = render::render_info();
  for (const char* key : {"gl_vendor", "gl_renderer", "gl_version", "device_requested", "egl_device"})
    benchmark::AddCustomContext(key, info.at(key).get<std::string>());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
