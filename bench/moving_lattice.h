// The scaling benchmarks' problem (bench_dem_scaling, bench_scaling_interleaved): every sphere is
// in the same local state whatever N, so the cost per sphere-step must stay flat if the solver is
// linear in N. N spheres (r 3 mm, the heap-lift material) in columns of 10 resting on a steel floor
// under gravity, each sphere in Hertz–Mindlin contact (with history) with the one below, the
// columns 2 % apart (their neighbours are in the Verlet list, not touching). The lattice and the
// floor move together at 0.2 m/s, so nothing slides but the list is rebuilt every ~125 steps and
// the rebuild is part of the cost. `shuffled` adds the spheres in random order, as a particle
// factory does; the solver's spatial re-sort must then recover the locality of the lattice order.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "repose/dem/world.h"

namespace bench {

/// The lattice of N spheres on `threads` threads, settled under its weight (2,000 untimed steps).
inline repose::dem::World movingLattice(int spheres, int threads, bool shuffled) {
  constexpr double r = 0.003, vertical = 2 * r, lateral = 2 * r * 1.02;
  constexpr int layers = 10;
  const int columns = (spheres + layers - 1) / layers;
  const int nx = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(columns))));
  repose::dem::WorldDef def;
  def.threads = threads;
  repose::dem::World world(def);
  const repose::dem::MaterialId seed = world.addMaterial({8.4e6, 0.35, 461});
  const repose::dem::MaterialId steel = world.addMaterial({8.2e10, 0.28, 7850});
  world.setPairProperties(seed, seed, {0.41, 0.4, 0.05});
  world.setPairProperties(seed, steel, {0.41, 0.4, 0.05});
  const Eigen::Vector3d drift(0.2, 0, 0);
  world.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), steel, drift});
  const repose::dem::ClumpTypeId ball = world.addClumpType({{Eigen::Vector3d::Zero()}, {r}}, seed);
  std::vector<Eigen::Vector3d> centres;
  for (int k = 0; k < spheres; ++k) {
    const int column = k / layers, layer = k % layers;
    centres.emplace_back(lateral * (column % nx), lateral * (column / nx), r + vertical * layer);
  }
  if (shuffled) std::shuffle(centres.begin(), centres.end(), std::mt19937(12345));
  for (const Eigen::Vector3d& c : centres) {
    repose::dem::ClumpInit init{repose::dem::Pose{c}};
    init.velocity = drift;
    world.addClump(ball, init);
  }
  world.advance(2000);  // the columns settle under their weight, untimed
  return world;
}

}  // namespace bench
