// Results do not depend on the thread count: contacts write their own slots and each body sums
// its terms in a fixed order, whether it finishes in its thread's pass or after the barrier.
#include <doctest/doctest.h>

#include "repose/dem/scenarios.h"

namespace {

std::uint64_t runBed(int threads, int spheresPerClump, const char* rolling) {
  dem::BedDef def;
  def.bodies = 600 / spheresPerClump;
  def.spheresPerClump = spheresPerClump;
  def.radius = 2e-3;
  def.spacing = 1.02;
  def.initialSpeed = 3.0;
  def.world.threads = threads;
  def.world.parallelThreshold = 0;  // every loop parallel, even for this small bed
  def.world.contact.rolling = rolling;
  dem::World world = dem::makeBoxBed(def);
  std::size_t contactSteps = 0;  // a granular gas: contacts come and go, count them all
  for (int k = 0; k < 3000; ++k) {
    world.step();
    contactSteps += world.contactCount();
  }
  CHECK(contactSteps > 3000);
  return world.stateHash();
}

}  // namespace

TEST_CASE("dem determinism: 1 and 2 threads give the same state hash (spheres, type A)") {
  CHECK(runBed(1, 1, "type_a") == runBed(2, 1, "type_a"));
}

TEST_CASE("dem determinism: 1 and 2 threads give the same state hash (clumps, type C)") {
  CHECK(runBed(1, 5, "type_c") == runBed(2, 5, "type_c"));
}

TEST_CASE("dem determinism: 1 and 3 threads give the same state hash (clumps, type A)") {
  // Three blocks: the middle one both receives column pairs from a lower block and sends them on.
  CHECK(runBed(1, 5, "type_a") == runBed(3, 5, "type_a"));
}

TEST_CASE("dem determinism: the hash changes when the state does") {
  dem::BedDef def;
  def.bodies = 50;
  dem::World a = dem::makeBoxBed(def);
  def.seed = 2;
  dem::World b = dem::makeBoxBed(def);
  CHECK(a.stateHash() != b.stateHash());
}
