// Training and prediction cost of the pointing learners on a paper-sized set (391 samples,
// 4 inputs, 7 outputs): one fit each, as a restart loop repeats it 50 times.
#include "learner/elm.h"
#include "learner/mlp.h"
#include "learner/static_reservoir.h"
#include "tests/learner/pointing_synthetic.h"

#include <benchmark/benchmark.h>

namespace eyehand::learner {
namespace {

const testing::SyntheticSet& train_set() {
  static const testing::SyntheticSet set = testing::synthetic_set(391, 11);
  return set;
}

template <class Model, class Config>
void fit_once(benchmark::State& state) {
  const auto& set = train_set();
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Config config;
    config.seed = seed++;
    Model model(config);
    model.fit(set.inputs, set.targets);
    benchmark::DoNotOptimize(model.fitted());
  }
}

template <class Model, class Config>
void predict_set(benchmark::State& state) {
  const auto& set = train_set();
  Model model{Config{}};
  model.fit(set.inputs, set.targets);
  for (auto _ : state) benchmark::DoNotOptimize(model.predict(set.inputs).data());
}

BENCHMARK(fit_once<Mlp, MlpConfig>)->Name("fit/mlp")->Unit(benchmark::kMillisecond);
BENCHMARK(fit_once<Elm, ElmConfig>)->Name("fit/elm")->Unit(benchmark::kMillisecond);
BENCHMARK(fit_once<StaticReservoir, StaticReservoirConfig>)->Name("fit/src")->Unit(benchmark::kMillisecond);
BENCHMARK(predict_set<Mlp, MlpConfig>)->Name("predict391/mlp")->Unit(benchmark::kMicrosecond);
BENCHMARK(predict_set<Elm, ElmConfig>)->Name("predict391/elm")->Unit(benchmark::kMicrosecond);
BENCHMARK(predict_set<StaticReservoir, StaticReservoirConfig>)->Name("predict391/src")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace eyehand::learner

BENCHMARK_MAIN();
