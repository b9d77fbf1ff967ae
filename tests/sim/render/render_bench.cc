// Stereo 640x480 render + read-back, stereo pairs per second: ours against MuJoCo
// 2.2.2's off-screen renderer on the same URDF and camera poses, in one run.
//
//   build/bin/bench_render                 (9 interleaved repetitions, medians, then the ratio)
//   EYEHAND_BENCH_DUMP=DIR build/bin/bench_render   also writes both renderers' eyes as PNG
#include "sim/render/egl_context.h"
#include "sim/render/renderer.h"
#include "tests/sim/render/test_scenes.h"

#ifdef EYEHAND_RENDER_BENCH_RIG
#include "tests/sim/render/rig_scene.h"
#endif
#ifdef EYEHAND_RENDER_BENCH_MUJOCO
#include "tests/sim/render/mujoco_peer.h"
#endif

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace eyehand::render {
namespace {

// What is drawn: the rig at a fixed posture with the head fixating the hand LED, or a
// small hand-built table scene when the rig or kinematics are not built.
struct BenchScene {
  PinholeCamera camera = PinholeCamera::from_hfov(640, 480, 50.0 * M_PI / 180.0);
  std::string description;
  const model::RobotModel* model = nullptr;
  std::vector<Eigen::Isometry3d> links;
  Eigen::Isometry3d left, right;
#ifdef EYEHAND_RENDER_BENCH_RIG
  std::unique_ptr<testing::RigScene> rig;
  Eigen::VectorXd q;
#endif
  model::RobotModel fallback;
};

BenchScene& scene() {
  static BenchScene* s = [] {
    auto* b = new BenchScene;  // lives for the whole program
#ifdef EYEHAND_RENDER_BENCH_RIG
    b->rig = std::make_unique<testing::RigScene>(testing::rig_urdf_path());
    const auto& kin = *b->rig->kinematics;
    b->q = Eigen::VectorXd::Zero(kin.dof());
    const double arm[7] = {0.3, 0.6, 0.0, 0.9, 0.0, 0.5, 0.0};
    for (int j = 0; j < 7; ++j) {
      b->q[kin.q_index(b->rig->model.joint_index("arm_joint_" + std::to_string(j + 1)))] = arm[j];
    }
    b->rig->aim_head(b->q, b->rig->led_position(b->q));
    b->links = kin.link_poses(b->q);
    b->left = b->links[b->rig->left_link];
    b->right = b->links[b->rig->right_link];
    b->model = &b->rig->model;
    int triangles = 0;
    for (const auto& l : b->model->links) {
      for (const auto& v : l.visuals) {
        if (v.geometry.mesh) triangles += static_cast<int>(v.geometry.mesh->indices.size() / 3);
      }
    }
    b->description = "rig " + testing::rig_urdf_path().string() + " (" + std::to_string(triangles) +
                     " mesh triangles)";
#else
    b->fallback = testing::table_scene();
    Eigen::Isometry3d led = Eigen::Isometry3d::Identity();
    led.translation() = Eigen::Vector3d(0.1, 0.0, 0.85);
    b->links = {Eigen::Isometry3d::Identity(), led};
    b->left = testing::look_at({0.9, -0.9, 1.4}, {0.0, 0.0, 0.8});
    b->right = b->left * Eigen::Translation3d(0.12, 0, 0);
    b->model = &b->fallback;
    b->description = "hand-built table scene (rig URDF or kinematics not built)";
#endif
    return b;
  }();
  return *s;
}

void dump(const std::string& name, const cv::Mat& bgr) {
  if (const char* dir = std::getenv("EYEHAND_BENCH_DUMP")) cv::imwrite(std::string(dir) + "/" + name + ".png", bgr);
}

void run_ours(benchmark::State& state, bool ground) {
  BenchScene& s = scene();
  RenderOptions options;
  options.ground = ground;
  Renderer renderer(*s.model, options);
  StereoImages pair;
  for (auto _ : state) {
    pair = renderer.render_stereo(s.camera, s.left, s.right, s.links);
    benchmark::DoNotOptimize(pair.left.data);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(renderer.context().gl_renderer() + "; " + std::to_string(renderer.objects_drawn()) +
                 " objects drawn for the pair");
  dump(std::string("ours") + (ground ? "" : "_noground") + "_left", pair.left);
  dump(std::string("ours") + (ground ? "" : "_noground") + "_right", pair.right);
}

void BM_OursStereo(benchmark::State& state) { run_ours(state, true); }
void BM_OursStereoNoGround(benchmark::State& state) { run_ours(state, false); }
BENCHMARK(BM_OursStereo)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OursStereoNoGround)->UseRealTime()->Unit(benchmark::kMillisecond);

// What the hand-eye loop asks for while it tracks the hand LED: each eye's local search
// window (97 px square) with the blur's margin, around the image centre where the head
// fixates it.
void BM_OursStereoRegions(benchmark::State& state) {
  BenchScene& s = scene();
  Renderer renderer(*s.model, RenderOptions{});
  const int side = 97 + 2 * 5;
  const cv::Rect window(s.camera.width / 2 - side / 2, s.camera.height / 2 - side / 2, side, side);
  StereoImages pair;
  for (auto _ : state) {
    pair = renderer.render_stereo(s.camera, s.left, s.right, s.links, {window, window});
    benchmark::DoNotOptimize(pair.left.data);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel("two " + std::to_string(side) + " px windows, with the ground; " +
                 std::to_string(renderer.objects_drawn()) + " objects drawn for the pair");
}
BENCHMARK(BM_OursStereoRegions)->UseRealTime()->Unit(benchmark::kMillisecond);

#if defined(EYEHAND_RENDER_BENCH_MUJOCO) && defined(EYEHAND_RENDER_BENCH_RIG)
void run_mujoco(benchmark::State& state, bool ground) {
  BenchScene& s = scene();
  bench::MujocoStereo peer(*s.model, testing::rig_urdf_path(), s.camera, ground);
  peer.set_joints(*s.model, s.model->movable_joints(), s.q);
  std::vector<unsigned char> left(3 * s.camera.width * s.camera.height), right(left.size());
  for (auto _ : state) {
    peer.render(s.left, s.right, &left, &right);
    benchmark::DoNotOptimize(left.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(peer.notes());
  for (int eye = 0; eye < 2; ++eye) {
    cv::Mat rgb(s.camera.height, s.camera.width, CV_8UC3, eye == 0 ? left.data() : right.data()), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    cv::flip(bgr, bgr, 0);  // MuJoCo reads bottom row first
    dump(std::string("mujoco") + (ground ? "" : "_noground") + (eye == 0 ? "_left" : "_right"), bgr);
  }
}
void BM_MujocoStereo(benchmark::State& state) { run_mujoco(state, true); }
void BM_MujocoStereoNoGround(benchmark::State& state) { run_mujoco(state, false); }
BENCHMARK(BM_MujocoStereo)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MujocoStereoNoGround)->UseRealTime()->Unit(benchmark::kMillisecond);
#endif

// Console output as usual, plus the fps of each benchmark (median when repeated).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const auto fps = run.counters.find("fps");
      if (fps == run.counters.end()) continue;
      const std::string name = run.run_name.function_name;
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "median") median_[name] = fps->second.value;
      } else {
        last_[name] = fps->second.value;
      }
    }
  }
  double fps(const std::string& name) const {
    if (auto it = median_.find(name); it != median_.end()) return it->second;
    if (auto it = last_.find(name); it != last_.end()) return it->second;
    return 0.0;
  }
  bool has_median() const { return !median_.empty(); }

 private:
  std::map<std::string, double> median_, last_;
};

}  // namespace
}  // namespace eyehand::render

int main(int argc, char** argv) {
  // --render-device=auto|software|N (or EYEHAND_RENDER_DEVICE): the EGL device of both.
  std::vector<char*> args;
  bool repetitions_given = false;
  const std::string device_flag = "--render-device=";
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], device_flag.c_str(), device_flag.size()) == 0) {
      ::setenv(eyehand::render::kRenderDeviceVariable, argv[i] + device_flag.size(), 1);
      continue;
    }
    repetitions_given |= std::strncmp(argv[i], "--benchmark_repetitions", 23) == 0;
    args.push_back(argv[i]);
  }
  // Repetitions of ours and MuJoCo's interleave at random, so that a change of machine
  // load during the run hits both alike.
  std::string reps = "--benchmark_repetitions=9", aggregates = "--benchmark_report_aggregates_only=true";
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  if (!repetitions_given) {
    args.push_back(reps.data());
    args.push_back(aggregates.data());
    args.push_back(interleave.data());
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  using eyehand::render::scene;
  std::printf("scene: %s, stereo %dx%d per eye\n", scene().description.c_str(), scene().camera.width,
              scene().camera.height);
  // The device: EYEHAND_RENDER_DEVICE (auto, software or an index), for ours and MuJoCo's.
  const auto context = eyehand::render::EglContext::shared();
  std::printf("GL: %s | %s | %s | device %s: %s | EGL %s\n", context->gl_vendor().c_str(), context->gl_renderer().c_str(),
              context->gl_version().c_str(), context->requested_device().text().c_str(), context->egl_device().c_str(),
              context->egl_platform().c_str());
  eyehand::render::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const char* stat = reporter.has_median() ? "median" : "single run";
  const double ours = reporter.fps("BM_OursStereo");
  const double ours_bare = reporter.fps("BM_OursStereoNoGround");
  const double mujoco = reporter.fps("BM_MujocoStereo");
  const double mujoco_bare = reporter.fps("BM_MujocoStereoNoGround");
  std::printf("\nstereo pairs per second (%s of repetitions):\n", stat);
  std::printf("  with ground:    ours %7.1f   MuJoCo 2.2.2 %7.1f   ratio ours/MuJoCo %s\n", ours, mujoco,
              mujoco > 0 ? std::to_string(ours / mujoco).substr(0, 4).c_str() : "n/a");
  std::printf("  without ground: ours %7.1f   MuJoCo 2.2.2 %7.1f   ratio ours/MuJoCo %s\n", ours_bare, mujoco_bare,
              mujoco_bare > 0 ? std::to_string(ours_bare / mujoco_bare).substr(0, 4).c_str() : "n/a");
  benchmark::Shutdown();
  return 0;
}
