// Throughput of `eyehand sweep --jobs 2` against `--jobs 1` on the same plan: the pointing
// experiment trained on a small collected data set, several seeds. The two are run in
// alternating order within each repetition, so load changes on the machine hit both alike;
// the median ratio is printed at the end (goal: >= 1.8 on 2 cores).
// Repetitions: EYEHAND_BENCH_REPETITIONS (default 3); points: EYEHAND_BENCH_POINTS (default 6);
// EYEHAND_BENCH_POINTS_PER_WORKER=1 runs a process per point (the start-up paid by every
// point, as before workers ran several), unset: one worker process per job for the sweep.
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::max(1, std::atoi(v)) : fallback;
}

void run_or_throw(const std::string& command) {
  const int st = std::system(command.c_str());
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) throw std::runtime_error("failed: " + command);
}

struct Fixture {
  fs::path root, plan;
  int points = env_int("EYEHAND_BENCH_POINTS", 6);
  std::string per_worker = std::getenv("EYEHAND_BENCH_POINTS_PER_WORKER")
                               ? std::string(" --points-per-worker ") + std::getenv("EYEHAND_BENCH_POINTS_PER_WORKER")
                               : "";
  Fixture() {
    root = fs::temp_directory_path() / ("eyehand_bench_sweep_" + std::to_string(::getpid()));
    fs::create_directories(root);
    run_or_throw(std::string(EYEHAND_PROGRAM) + " pointing collect --samples 140 --seed 5 --out " + (root / "data").string() +
                 " > " + (root / "collect.log").string() + " 2>&1");
    plan = root / "plan.yaml";
    std::ofstream(plan) << "experiment: pointing reproduce\nsettings: {restarts: 2, data: " << (root / "data").string()
                        << "}\nseeds: {from: 1, count: " << points << "}\n";
  }
  ~Fixture() { fs::remove_all(root); }
  // Seconds for the whole sweep into a fresh folder.
  double sweep_seconds(int jobs, int repetition) {
    const fs::path out = root / ("out_" + std::to_string(jobs) + "_" + std::to_string(repetition));
    const auto t0 = std::chrono::steady_clock::now();
    run_or_throw(std::string(EYEHAND_PROGRAM) + " sweep " + plan.string() + " --out " + out.string() + " --jobs " +
                 std::to_string(jobs) + per_worker + " > /dev/null");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fs::remove_all(out);
    return s;
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}
std::vector<double> g_ratios, g_jobs1, g_jobs2;

void BM_SweepJobs2OverJobs1(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    const int rep = static_cast<int>(g_ratios.size());
    double t1 = 0, t2 = 0;
    if (rep % 2 == 0) t1 = f.sweep_seconds(1, rep), t2 = f.sweep_seconds(2, rep);
    else t2 = f.sweep_seconds(2, rep), t1 = f.sweep_seconds(1, rep);
    state.SetIterationTime(t1 + t2);
    state.counters["jobs1_s"] = t1;
    state.counters["jobs2_s"] = t2;
    state.counters["points"] = f.points;
    state.counters["ratio"] = t1 / t2;  // throughput of --jobs 2 over --jobs 1
    g_ratios.push_back(t1 / t2);
    g_jobs1.push_back(t1);
    g_jobs2.push_back(t2);
  }
}
BENCHMARK(BM_SweepJobs2OverJobs1)
    ->Iterations(1)
    ->Repetitions(env_int("EYEHAND_BENCH_REPETITIONS", 3))
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (!g_ratios.empty())
    std::printf("sweep of %d points%s: --jobs 1 median %.2f s, --jobs 2 median %.2f s; throughput ratio jobs2/jobs1 median %.2f "
                "over %zu interleaved repetitions (goal >= 1.8 on 2 cores)\n",
                fixture().points, fixture().per_worker.c_str(), median(g_jobs1), median(g_jobs2), median(g_ratios), g_ratios.size());
  return 0;
}
