#include <benchmark/benchmark.h>

#include "repose/doe/coding.h"

using namespace repose;

// Design coding throughput (the DEM benchmarks join here).
static void BM_EncodeDesign(benchmark::State& state) {
  const std::vector<doe::Factor> f{{"A", 0.2, 0.6}, {"B", 0.01, 0.09}, {"C", 0.3, 0.7}, {"D", 0.01, 0.09}};
  doe::Matrix m(static_cast<std::size_t>(state.range(0)), std::vector<double>{0.3, 0.02, 0.5, 0.05});
  for (auto _ : state) benchmark::DoNotOptimize(doe::encode(m, f));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EncodeDesign)->Arg(1000);

BENCHMARK_MAIN();
