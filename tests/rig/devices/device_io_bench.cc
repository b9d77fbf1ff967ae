// Per-tick I/O latency of the serial backends through their emulators (which hold
// every reply for its wire time at the configured baud rate): one tick is a new
// position target, Rig::step() (which waits for a measurement taken after the
// command) and a read, with the backends' tick pacing off. Counters: median and 99th percentile in ms, and the median
// against the 40 ms control tick.
#include "rig/rig.h"
#include "tests/rig/device_rigs.h"
#include "tests/rig/rig_test_support.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace {

using namespace eyehand::rig;
using namespace eyehand::rig::testing;

// Without pacing: step() then returns as soon as the I/O is done, which is what is measured.
std::string unpaced(std::string yaml) {
  const auto at = yaml.find("timeout: ");
  return yaml.insert(at, "pace: false, ");
}

void run_ticks(benchmark::State& state, Rig& rig, const std::string& group) {
  rig.activate();
  JointGroup& g = rig.joint_group(group);
  std::vector<double> ms;
  std::uint64_t t = 0;
  for (auto _ : state) {
    std::vector<double> q = g.last_command();
    const auto& j = g.spec().joints[0];
    q[0] = std::clamp(0.3 * std::sin(0.2 * static_cast<double>(t++)), j.lower, j.upper);
    const auto t0 = std::chrono::steady_clock::now();
    const Status w = g.write(JointCommand::position(q));
    const Status s = rig.step();
    JointGroupState st;
    const Status r = g.read(st);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!w || !s || !r) state.SkipWithError((w ? s ? r : s : w).to_string().c_str());
  }
  std::sort(ms.begin(), ms.end());
  if (ms.empty()) return;
  const double median = ms[ms.size() / 2];
  const double p99 = ms[std::min(ms.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * ms.size())) - 1)];
  state.counters["median_ms"] = median;
  state.counters["p99_ms"] = p99;
  state.counters["median_per_40ms_tick"] = median / 40.0;
}

void BM_PtuTick(benchmark::State& state) {
  const auto baud = static_cast<unsigned>(state.range(0));
  auto emu = make_test_ptu(baud);
  Rig rig(config_from_text(unpaced(ptu_rig_yaml(emu->device_path().string(), baud))));
  run_ticks(state, rig, "head");
}
BENCHMARK(BM_PtuTick)->Arg(9600)->Arg(115200)->Iterations(200)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DynamixelTick(benchmark::State& state) {
  auto emu = make_test_dynamixel_chain();
  Rig rig(config_from_text(unpaced(dynamixel_rig_yaml(emu->device_path().string()))));
  run_ticks(state, rig, "arm");  // one step serves arm and head: 9 servos
}
BENCHMARK(BM_DynamixelTick)->Iterations(500)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
