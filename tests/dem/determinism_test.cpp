// Results do not depend on the thread count: contacts write their own slots and each body sums
// its terms in a fixed order, whether it finishes at its turn or after its thread's block.
#include <algorithm>
#include <cstdint>
#include <random>

#include <doctest/doctest.h>

#include "repose/dem/scenarios.h"

using namespace repose;

namespace {

// A granular gas of 600 spheres in a box, every loop parallel even for this small bed.
dem::BedDef gasBed(int threads, int spheresPerClump) {
  dem::BedDef def;
  def.bodies = static_cast<std::size_t>(600 / spheresPerClump);
  def.spheresPerClump = spheresPerClump;
  def.radius = 2e-3;
  def.spacing = 1.02;
  def.initialSpeed = 3.0;
  def.world.threads = threads;
  def.world.parallelThreshold = 0;
  return def;
}

std::uint64_t runBed(int threads, int spheresPerClump, const char* rolling) {
  dem::BedDef def = gasBed(threads, spheresPerClump);
  def.world.contact.rolling = rolling;
  dem::World world = dem::makeBoxBed(def);
  std::size_t contactSteps = 0;  // contacts come and go, count them all
  for (int k = 0; k < 3000; ++k) {
    world.step();
    contactSteps += world.contactCount();
  }
  CHECK(contactSteps > 3000);
  return world.stateHash();
}

// The same bed with one box face moving, run by step() (chunk 0) or by advance(chunk): a body
// drifts into the next step within the contact pass, and the walls move after it.
std::uint64_t runMovingBed(int threads, std::int64_t chunk) {
  const dem::BedDef def = gasBed(threads, 5);
  dem::World world = dem::makeBoxBed(def);
  world.setWallVelocity(0, {0.02, 0.03, 0.05});
  constexpr std::int64_t total = 3000;
  if (chunk == 0)
    for (std::int64_t k = 0; k < total; ++k) world.step();
  else
    for (std::int64_t done = 0; done < total; done += chunk) world.advance(std::min(chunk, total - done));
  CHECK(world.stepCount() == total);
  CHECK(world.profile().listRebuilds > 20);  // the list changes within the chunks
  return world.stateHash();
}

// The moving bed again, its thread count switched between 1, 2 and 3 every `chunk` steps: each
// call of advance() runs in a region of its own and re-cuts the blocks for its threads.
std::uint64_t runSwitchingThreads(std::int64_t chunk) {
  dem::World world = dem::makeBoxBed(gasBed(1, 5));
  world.setWallVelocity(0, {0.02, 0.03, 0.05});
  constexpr std::int64_t total = 3000;
  for (std::int64_t done = 0, k = 0; done < total; done += chunk, ++k) {
    world.setThreads(static_cast<int>(1 + k % 3));
    world.advance(std::min(chunk, total - done));
  }
  return world.stateHash();
}

// The clump gas with a gas of single spheres above it, which falls into it: a single sphere takes
// its column terms from a running sum where its thread writes them all in pair order, and from
// the slots otherwise; a clump, always from the slots (forces.cpp). With `switching` the thread
// count goes 1, 2, 3, 1, … every 250 steps, so that single spheres change from one way to the other.
std::uint64_t runMixedBed(int threads, bool switching = false) {
  dem::World world = dem::makeBoxBed(gasBed(threads, 5));
  const Eigen::Vector3d top = world.wallPlane(1).point;
  constexpr double r = 2e-3, pitch = 2 * r * 1.05;
  const dem::ClumpTypeId ball = world.addClumpType({{Eigen::Vector3d::Zero()}, {r}}, 0);
  double highest = 0;
  for (std::size_t s = 0; s < world.sphereCount(); ++s) highest = std::max(highest, world.spherePosition(s).z());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::size_t added = 0;
  for (double z = highest + r + pitch; z < top.z() - pitch; z += pitch)
    for (double y = pitch; y < top.y() - pitch; y += pitch)
      for (double x = pitch; x < top.x() - pitch; x += pitch) {
        dem::ClumpInit init{dem::Pose{Eigen::Vector3d(x, y, z)}};
        init.velocity = 3.0 * Eigen::Vector3d(u(rng), u(rng), u(rng) - 1);
        world.addClump(ball, init);
        ++added;
      }
  CHECK(added > 100);
  std::size_t mixedSteps = 0;  // steps with a contact between a single sphere and a clump
  for (int k = 0; k < 3000; ++k) {
    if (switching && k % 250 == 0) world.setThreads(1 + k / 250 % 3);
    world.step();
    const auto pairs = world.contactPairs();
    mixedSteps += std::any_of(pairs.begin(), pairs.end(), [&](const auto& p) {
      return world.bodyType(world.sphereBody(p.first)) != world.bodyType(world.sphereBody(p.second));
    });
  }
  CHECK(mixedSteps > 300);
  return world.stateHash();
}

}  // namespace

TEST_CASE("dem determinism: advance(n) gives the bits of n calls of step()") {
  const std::uint64_t stepped = runMovingBed(1, 0);
  CHECK(runMovingBed(1, 3000) == stepped);
  CHECK(runMovingBed(1, 7) == stepped);
  CHECK(runMovingBed(2, 3000) == stepped);
  CHECK(runMovingBed(3, 100) == stepped);
}

TEST_CASE("dem determinism: after advance(n) every body's force is that of the last step, as after n steps") {
  // Within a batch the kicks take the forces from registers; the batch stores them where it ends.
  const dem::BedDef def = gasBed(1, 5);
  dem::World stepped = dem::makeBoxBed(def);
  dem::World advanced = dem::makeBoxBed(gasBed(2, 5));
  for (int k = 0; k < 1500; ++k) stepped.step();
  advanced.advance(1500);
  REQUIRE(advanced.stateHash() == stepped.stateHash());
  std::size_t same = 0, notGravityOnly = 0;
  for (std::size_t b = 0; b < stepped.bodyCount(); ++b) {
    same += advanced.bodyForce(b) == stepped.bodyForce(b);
    notGravityOnly += stepped.bodyForce(b) != stepped.bodyMass(b) * def.world.gravity;
  }
  CHECK(same == stepped.bodyCount());
  CHECK(notGravityOnly > 0);  // some bodies touch something, so a stale force would show
}

TEST_CASE("dem determinism: switching the thread count between calls of advance keeps the bits") {
  CHECK(runSwitchingThreads(250) == runMovingBed(1, 0));
}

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

TEST_CASE("dem determinism: 1, 2 and 3 threads give the same state hash (single spheres and clumps together)") {
  const std::uint64_t one = runMixedBed(1);
  CHECK(runMixedBed(2) == one);
  CHECK(runMixedBed(3) == one);
  CHECK(runMixedBed(1, true) == one);
}

TEST_CASE("dem determinism: the hash changes when the state does") {
  dem::BedDef def;
  def.bodies = 50;
  dem::World a = dem::makeBoxBed(def);
  def.seed = 2;
  dem::World b = dem::makeBoxBed(def);
  CHECK(a.stateHash() != b.stateHash());
}
