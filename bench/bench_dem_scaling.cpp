#include <benchmark/benchmark.h>

#include <algorithm>

#include "moving_lattice.h"
#include "repose/dem/world.h"

using namespace repose;

// Cost of one DEM step against the number of spheres (docs/PERFORMANCE.md "DEM vs LIGGGHTS",
// issue 4: "cost grows linearly with the number of spheres"), on the lattice of moving_lattice.h.
// Each size runs alone for a second, so sizes run minutes apart see different hosts;
// bench_scaling_interleaved measures their ratio in the same minutes.
namespace {

// An iteration is 10 steps of World::advance, as runUntil takes them between its checks (a body
// drifts into the next step within the contact pass); items are sphere-steps.
constexpr std::int64_t kStepsPerIteration = 10;

void BM_DemStepMovingLattice(benchmark::State& state) {
  const int spheres = static_cast<int>(state.range(0));
  dem::World world = bench::movingLattice(spheres, static_cast<int>(state.range(1)), state.range(2) != 0);
  world.resetProfile();
  for (auto _ : state) world.advance(kStepsPerIteration);
  state.SetItemsProcessed(state.iterations() * kStepsPerIteration * static_cast<std::int64_t>(world.sphereCount()));
  const dem::Profile& p = world.profile();
  const double steps = static_cast<double>(std::max<std::int64_t>(1, p.steps));
  state.counters["contacts_per_sphere"] =
      static_cast<double>(p.pairContacts + p.wallContacts) / steps / static_cast<double>(world.sphereCount());
  state.counters["rebuilds_per_1k_steps"] = 1000.0 * static_cast<double>(p.listRebuilds) / steps;
}
BENCHMARK(BM_DemStepMovingLattice)
    ->ArgNames({"spheres", "threads", "shuffled"})
    ->ArgsProduct({{2000, 8000, 32000}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
