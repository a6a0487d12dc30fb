#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "repose/dem/world.h"

// Cost of one DEM step against the number of spheres (docs/PERFORMANCE.md "DEM vs LIGGGHTS",
// issue 4: "cost grows linearly with the number of spheres"). Every sphere is in the same local
// state whatever N, so the cost per sphere-step must stay flat if the solver is linear in N:
// N spheres (r 3 mm, the heap-lift material) in columns of 10 resting on a steel floor under
// gravity, each sphere in Hertz–Mindlin contact (with history) with the one below, the columns
// 2 % apart (their neighbours are in the Verlet list, not touching). The lattice and the floor
// move together at 0.2 m/s, so nothing slides but the list is rebuilt every ~125 steps and the
// rebuild is part of the cost. `shuffled` adds the spheres in random order, as a particle factory
// does; the solver's spatial re-sort must then recover the locality of the lattice order.
namespace {

// An iteration is 10 steps of World::advance, as runUntil takes them between its checks (a body
// drifts into the next step within the contact pass); items are sphere-steps.
constexpr std::int64_t kStepsPerIteration = 10;

dem::World movingLattice(int spheres, int threads, bool shuffled) {
  constexpr double r = 0.003, vertical = 2 * r, lateral = 2 * r * 1.02;
  constexpr int layers = 10;
  const int columns = (spheres + layers - 1) / layers;
  const int nx = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(columns))));
  dem::WorldDef def;
  def.threads = threads;
  dem::World world(def);
  const dem::MaterialId seed = world.addMaterial({8.4e6, 0.35, 461});
  const dem::MaterialId steel = world.addMaterial({8.2e10, 0.28, 7850});
  world.setPairProperties(seed, seed, {0.41, 0.4, 0.05});
  world.setPairProperties(seed, steel, {0.41, 0.4, 0.05});
  const Eigen::Vector3d drift(0.2, 0, 0);
  world.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), steel, drift});
  const dem::ClumpTypeId ball = world.addClumpType({{Eigen::Vector3d::Zero()}, {r}}, seed);
  std::vector<Eigen::Vector3d> centres;
  for (int k = 0; k < spheres; ++k) {
    const int column = k / layers, layer = k % layers;
    centres.emplace_back(lateral * (column % nx), lateral * (column / nx), r + vertical * layer);
  }
  if (shuffled) std::shuffle(centres.begin(), centres.end(), std::mt19937(12345));
  for (const Eigen::Vector3d& c : centres) {
    dem::ClumpInit init{dem::Pose{c}};
    init.velocity = drift;
    world.addClump(ball, init);
  }
  world.advance(2000);  // the columns settle under their weight, untimed
  return world;
}

void BM_DemStepMovingLattice(benchmark::State& state) {
  const int spheres = static_cast<int>(state.range(0));
  dem::World world = movingLattice(spheres, static_cast<int>(state.range(1)), state.range(2) != 0);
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
