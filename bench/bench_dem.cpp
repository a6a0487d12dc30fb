#include <benchmark/benchmark.h>

#include "repose/dem/scenarios.h"

using namespace repose;

// DEM throughput on a dense bed settling in a box under gravity: arguments are spheres,
// spheres per clump, OpenMP threads. The bed is a packed lattice of aligned clumps (bounding
// boxes touching) that has already run 300 steps, so contacts and history are in their steady
// state. items_per_second is sphere-steps per second of wall-clock time; an iteration is 10 steps
// of World::advance, as runUntil takes them between its checks.
constexpr std::int64_t kStepsPerIteration = 10;

static void BM_DemBed(benchmark::State& state) {
  const auto spheres = static_cast<std::size_t>(state.range(0));
  const int perClump = static_cast<int>(state.range(1));
  dem::BedDef def;
  def.bodies = spheres / static_cast<std::size_t>(perClump);
  def.spheresPerClump = perClump;
  def.radius = perClump == 1 ? 3e-3 : 2.3e-3;
  def.spacing = 1.0;
  def.jitter = 0;
  def.initialSpeed = 0.05;
  def.randomOrientation = false;  // aligned clumps, boxes touching: a dense bed of clumps too
  def.world.threads = static_cast<int>(state.range(2));
  dem::World world = dem::makeBoxBed(def);
  world.advance(300);
  world.resetProfile();
  for (auto _ : state) world.advance(kStepsPerIteration);
  const dem::Profile& p = world.profile();
  state.SetItemsProcessed(state.iterations() * kStepsPerIteration * static_cast<std::int64_t>(world.sphereCount()));
  state.counters["contacts/sphere"] =
      static_cast<double>(world.contactCount()) / static_cast<double>(world.sphereCount());
  state.counters["rebuild_every"] =
      p.listRebuilds ? static_cast<double>(p.steps) / static_cast<double>(p.listRebuilds) : 0;
  state.counters["integrate%"] = 100 * p.integrate / p.total();
  state.counters["neighbours%"] = 100 * p.neighbours / p.total();
  state.counters["contacts%"] = 100 * p.contacts / p.total();
  state.counters["gather%"] = 100 * p.gather / p.total();
}
BENCHMARK(BM_DemBed)
    ->ArgNames({"spheres", "per_clump", "threads"})
    ->Args({10000, 1, 1})
    ->Args({10000, 1, 2})
    ->Args({50000, 1, 1})
    ->Args({50000, 1, 2})
    ->Args({10000, 10, 1})
    ->Args({10000, 10, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

BENCHMARK_MAIN();
