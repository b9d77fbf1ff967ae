// Update and recall speed of the 10x10 by 10x10x10 Hebbian network: the sparse, lazily
// normalised update against the dense reference of SPEC 3. Prints the ratio.
#include "learner/hebbian_network.h"
#include "learner/neuron_allocation.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>

namespace {

using namespace eyehand::learner;

constexpr int kSamples = 4096;

struct Fixture {
  PopulationCode sensory, motor;
  std::vector<Eigen::VectorXd> s01, m01;
  explicit Fixture(double sigma)
      : sensory(PopulationCode::isotropic({uniform_centres(10), uniform_centres(10), uniform_centres(10)}, sigma)),
        motor(PopulationCode::isotropic({uniform_centres(10), uniform_centres(10)}, sigma)) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int i = 0; i < kSamples; ++i) {
      s01.push_back(Eigen::Vector3d(U(rng), U(rng), U(rng)));
      m01.push_back(Eigen::Vector2d(U(rng), U(rng)));
    }
  }
};

double sigma_of(const benchmark::State& state) { return state.range(0) / 1000.0; }

// Full training step as the network runs it: encode both populations, sparse update.
void BM_Update(benchmark::State& state) {
  const double sigma = sigma_of(state);
  const Fixture f(sigma);
  HebbianWeights w = HebbianWeights::random(100, 1000, 1);
  SparseActivity pv, pe;
  Eigen::VectorXd pe_dense(100);
  std::size_t i = 0, nnz = 0;
  for (auto _ : state) {
    f.sensory.encode(f.s01[i % kSamples], pv);
    f.motor.encode(f.m01[i % kSamples], pe);
    pe_dense.setZero();
    for (std::size_t k = 0; k < pe.index.size(); ++k) pe_dense[pe.index[k]] = pe.value[k];
    w.update(pv, pe_dense, 0.01, 10.0);
    nnz += pv.nonzeros();
    ++i;
  }
  state.counters["updates_per_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
  state.counters["nnz_pv"] = static_cast<double>(nnz) / static_cast<double>(i);
}

// Recall: encode the sensory input, ma = W pv.
void BM_Recall(benchmark::State& state) {
  const Fixture f(sigma_of(state));
  const HebbianWeights w = HebbianWeights::random(100, 1000, 1);
  SparseActivity pv;
  Eigen::VectorXd ma;
  std::size_t i = 0;
  for (auto _ : state) {
    f.sensory.encode(f.s01[i++ % kSamples], pv);
    w.motor_activity(pv, ma);
    benchmark::DoNotOptimize(ma.data());
  }
  state.counters["recalls_per_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
}

// Encoding alone (both populations), the part of an update that is not weight arithmetic.
void BM_Encode(benchmark::State& state) {
  const Fixture f(sigma_of(state));
  SparseActivity pv, pe;
  std::size_t i = 0;
  for (auto _ : state) {
    f.sensory.encode(f.s01[i % kSamples], pv);
    f.motor.encode(f.m01[i++ % kSamples], pe);
    benchmark::DoNotOptimize(pv.value.data());
  }
}

// The dense reference (dense activities, dense W, full renormalisation).
void BM_DenseReferenceUpdate(benchmark::State& state) {
  const Fixture f(sigma_of(state));
  Eigen::MatrixXd w = HebbianWeights::random(100, 1000, 1).dense();
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::VectorXd pv = f.sensory.encode_dense(f.s01[i % kSamples]);
    const Eigen::VectorXd pe = f.motor.encode_dense(f.m01[i % kSamples]);
    dense_reference_update(w, pv, pe, 0.01, 10.0);
    ++i;
  }
  state.counters["updates_per_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
}

// sigma x 1000 as the argument: the default 0.035, and a wide 0.075 for comparison.
BENCHMARK(BM_Update)->Arg(35)->Arg(75);
BENCHMARK(BM_Recall)->Arg(35)->Arg(75);
BENCHMARK(BM_Encode)->Arg(35);
BENCHMARK(BM_DenseReferenceUpdate)->Arg(35);

// Prints the fast/dense ratio (wall time) from the two measurements at the default sigma.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    // Plain runs, or the medians when run with --benchmark_repetitions.
    for (const Run& r : runs) {
      std::string name = r.benchmark_name();
      if (r.run_type == Run::RT_Aggregate) {
        if (r.aggregate_name != "median") continue;
        name = name.substr(0, name.size() - std::string("_median").size());
      }
      if (name == "BM_Update/35") fast_ = r.GetAdjustedRealTime();
      if (name == "BM_DenseReferenceUpdate/35") dense_ = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (fast_ > 0 && dense_ > 0)
      std::printf("sparse update is %.1fx faster than the dense reference (sigma 0.035)\n", dense_ / fast_);
  }

 private:
  double fast_ = 0, dense_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
