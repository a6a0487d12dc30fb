// Cost of the statistical tests at the sizes `repose measure` and `repose stats` meet: a batch of
// photos (n = 5…500) and Shapiro-Wilk's upper limit (n = 5000).
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "repose/doe/stats.h"

using namespace repose;

namespace {

std::vector<double> normalSample(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> d(20, 2);
  std::vector<double> x(n);
  for (auto& v : x) v = d(rng);
  return x;
}

void BM_ShapiroWilk(benchmark::State& state) {
  const auto x = normalSample(static_cast<std::size_t>(state.range(0)), 1);
  for (auto _ : state) benchmark::DoNotOptimize(doe::shapiroWilk(x));
}
BENCHMARK(BM_ShapiroWilk)->Arg(5)->Arg(50)->Arg(500)->Arg(5000);

void BM_KsOneSampleExact(benchmark::State& state) {
  const auto x = normalSample(static_cast<std::size_t>(state.range(0)), 2);
  for (auto _ : state) benchmark::DoNotOptimize(doe::ksOneSampleNormal(x, 20, 2, {.method = doe::KsMethod::Exact}));
}
BENCHMARK(BM_KsOneSampleExact)->Arg(5)->Arg(20)->Arg(99);

void BM_KsTwoSampleExact(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto x = normalSample(n, 3), y = normalSample(n, 4);
  for (auto _ : state) benchmark::DoNotOptimize(doe::ksTwoSample(x, y));
}
BENCHMARK(BM_KsTwoSampleExact)->Arg(10)->Arg(99);

void BM_WelchTTest(benchmark::State& state) {
  const auto x = normalSample(50, 5), y = normalSample(50, 6);
  for (auto _ : state) benchmark::DoNotOptimize(doe::welchTTest(x, y));
}
BENCHMARK(BM_WelchTTest);

void BM_Mahalanobis(benchmark::State& state) {
  Eigen::MatrixXd X(state.range(0), 3);
  const auto v = normalSample(static_cast<std::size_t>(X.size()), 7);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = v[static_cast<std::size_t>(i)];
  for (auto _ : state) benchmark::DoNotOptimize(doe::mahalanobisOutliers(X));
}
BENCHMARK(BM_Mahalanobis)->Arg(30)->Arg(500);

}  // namespace

BENCHMARK_MAIN();
