// What the twin's hardware path costs: the camera transport's effect on LED centroids
// (px) and its latency (ms), and a whole tick through the twin's devices and stream.
// One iteration each; the counters are medians and 99th percentiles over the frames.
//   bench_twin --benchmark_counters_tabular=true
#include "tools/twin/digital_twin.h"
#include "tools/twin/frame_stream.h"

#include "rig/load.h"
#include "rig/rig.h"
#include "rig/rig_config.h"
#include "tests/temp_dir.h"
#include "vision/led_detector.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <map>
#include <mutex>
#include <thread>

namespace {
namespace fs = std::filesystem;
using namespace eyehand;

const std::string kSimRig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml";

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

std::int64_t now_ns() { return std::chrono::steady_clock::now().time_since_epoch().count(); }

// Rendered pairs of the simulated rig with the arm moving, both eyes side by side.
std::vector<cv::Mat> rendered_frames(int n) {
  auto rig = rig::open_rig(kSimRig);
  rig->activate();
  std::vector<double> q = rig->arm().last_command();
  const std::vector<double> home = q;
  std::vector<cv::Mat> frames;
  for (int i = 0; i < n; ++i) {
    q[0] = home[0] + 0.3 * std::sin(0.11 * i);
    q[1] = home[1] + 0.2 * std::sin(0.07 * i);
    (void)rig->arm().write(rig::JointCommand::position(q));
    (void)rig->step();
    rig::Observation obs;
    if (!rig->observe(obs) || !obs.has_frame) continue;
    cv::Mat both;
    cv::hconcat(obs.frame.left, obs.frame.right, both);
    frames.push_back(both);
  }
  return frames;
}

// The hand LED's centroid in each eye.
std::optional<std::array<Eigen::Vector2d, 2>> red_centroids(const vision::LedDetector& d, const cv::Mat& both) {
  const int w = both.cols / 2;
  const auto l = d.detect(both(cv::Rect(0, 0, w, both.rows)).clone(), vision::Led::kRed);
  const auto r = d.detect(both(cv::Rect(w, 0, w, both.rows)).clone(), vision::Led::kRed);
  if (!l.seen || !r.seen) return std::nullopt;
  return std::array<Eigen::Vector2d, 2>{l.pixel, r.pixel};
}

void BM_TransportCentroidShiftAndLatency(benchmark::State& state) {
  const auto format = state.range(0) == 0 ? twin::StreamFormat::kMjpeg : twin::StreamFormat::kBmp;
  const std::vector<cv::Mat> frames = rendered_frames(150);
  const vision::LedDetector detector;
  for (auto _ : state) {
    eyehand::testing::TempDir tmp("bench_twin");
    twin::FrameStreamServer server(tmp.path() / "s.sock", tmp.path() / "s.stamps", {format, 95});
    const int w = frames.front().cols / 2, h = frames.front().rows;
    const std::string yaml = "name: t\ntick: 0.04\ncomponents:\n  stereo:\n    backend: opencv\n    source: " + server.url() +
                             "\n    api: ffmpeg\n    ffmpeg_options: \"" + server.ffmpeg_options() + "\"\n    stamps: " +
                             (tmp.path() / "s.stamps").string() + "\n    width: " + std::to_string(w) + "\n    height: " +
                             std::to_string(h) + "\n    fx: 686.2\n    baseline: 0.12\n";
    std::mutex mutex;
    std::map<std::int64_t, std::size_t> sent;  // stamp -> frame
    std::atomic<bool> stop{false};
    std::thread publisher([&] {
      for (std::size_t i = 0; !stop; i = (i + 1) % frames.size()) {
        const std::int64_t t = now_ns();
        {
          std::lock_guard lock(mutex);
          sent[t] = i;
        }
        server.publish(frames[i], t);
        std::this_thread::sleep_for(std::chrono::milliseconds(40));
      }
    });
    rig::Rig camera(rig::parse_rig_config(yaml, "transport.yaml", "."));
    camera.activate();
    std::vector<double> shift, latency;
    for (int k = 0; k < 140; ++k) {
      (void)camera.step();
      rig::Observation obs;
      if (!camera.observe(obs) || !obs.has_frame) continue;
      latency.push_back((now_ns() - obs.frame.stamp.time_ns) * 1e-6);
      std::size_t i;
      {
        std::lock_guard lock(mutex);
        i = sent.at(obs.frame.stamp.time_ns);
      }
      cv::Mat got;
      cv::hconcat(obs.frame.left, obs.frame.right, got);
      const auto a = red_centroids(detector, frames[i]), b = red_centroids(detector, got);
      if (a && b) for (int e = 0; e < 2; ++e) shift.push_back(((*a)[e] - (*b)[e]).norm());
    }
    stop = true;
    publisher.join();
    state.counters["centroid_shift_median_px"] = quantile(shift, 0.5);
    state.counters["centroid_shift_p99_px"] = quantile(shift, 0.99);
    state.counters["centroid_shift_max_px"] = quantile(shift, 1.0);
    state.counters["latency_median_ms"] = quantile(latency, 0.5);
    state.counters["latency_p99_ms"] = quantile(latency, 0.99);
    state.counters["frames"] = static_cast<double>(latency.size());
  }
  state.SetLabel(twin::stream_format_name(format));
}
BENCHMARK(BM_TransportCentroidShiftAndLatency)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

// A protocol's tick through the twin: write the arm and head, step (the PTU, the servo
// chain and the camera), observe. Latency: from a frame's exposure in the twin to the
// consumer's observation holding it.
void BM_TickThroughTheTwin(benchmark::State& state) {
  for (auto _ : state) {
    eyehand::testing::TempDir tmp("bench_twin");
    twin::TwinOptions options;
    options.rig = kSimRig;
    options.out = tmp.path() / "twin";
    options.calibrate = false;
    std::atomic<bool> stop{false};
    std::promise<twin::DigitalTwin*> ready;
    auto served = std::async(std::launch::async, [&] {  // its GL context is this thread's
      std::optional<twin::DigitalTwin> t;
      try {
        t.emplace(options);
      } catch (...) {
        ready.set_exception(std::current_exception());
        return twin::TwinStats{};
      }
      ready.set_value(&*t);
      t->run(stop);
      return t->stats();
    });
    twin::DigitalTwin* t = ready.get_future().get();
    auto rig = rig::open_rig(t->rig_file().string());
    rig->activate();
    std::vector<double> q = rig->arm().last_command();
    const std::vector<double> home = q;
    std::vector<double> latency, period, joint_gap;
    std::int64_t last = 0;
    for (int k = 0; k < 250; ++k) {
      q[1] = home[1] + 0.2 * std::sin(0.05 * k);
      (void)rig->arm().write(rig::JointCommand::position(q));
      (void)rig->step();
      rig::Observation obs;
      const rig::Status s = rig->observe(obs);
      const std::int64_t now = now_ns();
      if (last) period.push_back((now - last) * 1e-6);
      last = now;
      if (!s || !obs.has_frame) continue;
      latency.push_back((now - obs.frame.stamp.time_ns) * 1e-6);
      joint_gap.push_back(std::abs(obs.joint_state("arm").stamp.time_ns - obs.frame.stamp.time_ns) * 1e-6);
    }
    rig->deactivate();
    rig.reset();
    stop = true;
    const twin::TwinStats ts = served.get();
    state.counters["latency_median_ms"] = quantile(latency, 0.5);
    state.counters["latency_p99_ms"] = quantile(latency, 0.99);
    state.counters["tick_median_ms"] = quantile(period, 0.5);
    state.counters["tick_p99_ms"] = quantile(period, 0.99);
    state.counters["arm_stamp_gap_p99_ms"] = quantile(joint_gap, 0.99);
    state.counters["twin_step_median_ms"] = ts.step_ms_median;
    state.counters["observed_frames"] = static_cast<double>(latency.size());
  }
}
BENCHMARK(BM_TickThroughTheTwin)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
