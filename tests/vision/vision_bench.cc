// Per-tick vision cost on a 640x480 stereo pair showing both LEDs, on one core:
// full-frame search and local window search (both eyes, both LEDs), plus triangulation.
// Run with --benchmark_repetitions=N for medians (the default below is 10).
#include "vision/led_detector.h"
#include "vision/stereo_geometry.h"

#include "tests/vision/synthetic_scene.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

namespace {

using eyehand::vision::Led;
using eyehand::vision::LedDetector;
using eyehand::vision::testing::Disk;

struct StereoScene {
  cv::Mat left, right;
  Eigen::Vector2d red_left{350.3, 260.7}, red_right{310.3, 260.7};
  Eigen::Vector2d blue_left{250.6, 300.2}, blue_right{220.6, 300.2};
};

const StereoScene& scene() {
  static const StereoScene s = [] {
    StereoScene out;
    using eyehand::vision::testing::kBlueLed;
    using eyehand::vision::testing::kRedLed;
    out.left = eyehand::vision::testing::frame_with({Disk{out.red_left, 6.0, kRedLed}, Disk{out.blue_left, 4.0, kBlueLed}}, 1);
    out.right = eyehand::vision::testing::frame_with({Disk{out.red_right, 6.0, kRedLed}, Disk{out.blue_right, 4.0, kBlueLed}}, 2);
    return out;
  }();
  return s;
}

void BM_FullSearchStereoBothLeds(benchmark::State& state) {
  cv::setNumThreads(1);
  const StereoScene& s = scene();
  const LedDetector detector;
  for (auto _ : state) {
    for (const cv::Mat* image : {&s.left, &s.right}) {
      for (Led led : {Led::kRed, Led::kBlue}) benchmark::DoNotOptimize(detector.detect_full(*image, led));
    }
  }
}
BENCHMARK(BM_FullSearchStereoBothLeds)->Unit(benchmark::kMillisecond)->Repetitions(10)->ReportAggregatesOnly(true);

void BM_LocalSearchStereoBothLeds(benchmark::State& state) {
  cv::setNumThreads(1);
  const StereoScene& s = scene();
  const LedDetector detector;
  // Last positions a few pixels off, as after a tick of motion.
  const Eigen::Vector2d motion(4.0, -3.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(detector.detect_local(s.left, Led::kRed, s.red_left + motion));
    benchmark::DoNotOptimize(detector.detect_local(s.left, Led::kBlue, s.blue_left + motion));
    benchmark::DoNotOptimize(detector.detect_local(s.right, Led::kRed, s.red_right + motion));
    benchmark::DoNotOptimize(detector.detect_local(s.right, Led::kBlue, s.blue_right + motion));
  }
}
BENCHMARK(BM_LocalSearchStereoBothLeds)->Unit(benchmark::kMicrosecond)->Repetitions(10)->ReportAggregatesOnly(true);

// The tracker as the loop uses it (local search, positions carried over), plus triangulation.
void BM_TrackerAndTriangulationStereoBothLeds(benchmark::State& state) {
  cv::setNumThreads(1);
  const StereoScene& s = scene();
  eyehand::vision::LedTracker tracker;
  const eyehand::vision::StereoGeometry camera;
  for (auto _ : state) {
    for (Led led : {Led::kRed, Led::kBlue}) {
      const auto o = tracker.update(s.left, s.right, led);
      benchmark::DoNotOptimize(eyehand::vision::triangulate(camera, o.left.pixel, o.right.pixel));
    }
  }
}
BENCHMARK(BM_TrackerAndTriangulationStereoBothLeds)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
