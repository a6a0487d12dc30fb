// The cell grid + Verlet list finds exactly the touching sphere pairs a brute-force O(N²) search
// finds, on random polydisperse packings of spheres and clumps, also after many list rebuilds.
#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include <doctest/doctest.h>

#include "repose/dem/scenarios.h"
#include "repose/dem/world.h"

using namespace repose;

namespace {

std::set<std::pair<std::size_t, std::size_t>> bruteForcePairs(const dem::World& w) {
  std::set<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < w.sphereCount(); ++i)
    for (std::size_t j = i + 1; j < w.sphereCount(); ++j) {
      if (w.sphereBody(i) == w.sphereBody(j)) continue;
      if ((w.spherePosition(j) - w.spherePosition(i)).norm() < w.sphereRadius(i) + w.sphereRadius(j))
        out.insert({i, j});
    }
  return out;
}

std::set<std::pair<std::size_t, std::size_t>> listPairs(const dem::World& w) {
  const auto v = w.contactPairs();
  return {v.begin(), v.end()};
}

}  // namespace

TEST_CASE("dem neighbours: cell list equals brute force on random polydisperse packings") {
  for (unsigned seed : {1u, 2u, 3u}) {
    dem::WorldDef def;
    def.gravity.setZero();
    def.timeStep = 1e-12;          // the overlapping random placement must not move
    def.maxOverlapFraction = 100;  // deep overlaps are the point here
    dem::World world(def);
    const auto m = world.addMaterial({8.4e6, 0.35, 461.5});
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<dem::ClumpTypeId> types;
    for (double r : {1e-3, 2e-3, 3.5e-3}) types.push_back(world.addClumpType({{Eigen::Vector3d::Zero()}, {r}}, m));
    types.push_back(world.addClumpType(dem::seedLikeClump(6, 2e-3), m));
    // Random (overlapping) placement in a 6 cm cube: many contacts at all distances.
    for (int k = 0; k < 1500; ++k) {
      dem::Pose p;
      p.position = 0.06 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      p.orientation = Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
      world.addClump(types[k % types.size()], p);
    }
    world.step();  // builds the list
    const auto brute = bruteForcePairs(world);
    CHECK(brute.size() > 500);
    CHECK(listPairs(world) == brute);
  }
}

TEST_CASE("dem neighbours: the Verlet list stays exact over rebuilds in a moving bed") {
  dem::BedDef def;
  def.bodies = 300;
  def.spheresPerClump = 3;
  def.radius = 2e-3;
  def.spacing = 1.05;
  def.initialSpeed = 0.5;
  dem::World world = dem::makeBoxBed(def);
  for (int round = 0; round < 5; ++round) {
    for (int k = 0; k < 400; ++k) world.step();
    CHECK(listPairs(world) == bruteForcePairs(world));
  }
  CHECK(world.profile().listRebuilds > 2);
}
