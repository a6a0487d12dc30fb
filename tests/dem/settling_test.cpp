// A bed of spheres (and one of clumps) settling in a closed box: the mechanical energy falls
// and no sphere leaves the box.
#include <algorithm>
#include <cstdio>

#include <doctest/doctest.h>

#include "repose/dem/scenarios.h"

using namespace repose;

namespace {

// Kinetic + gravitational potential energy (the elastic energy stored in contacts is not counted,
// see the tolerance below).
double mechanicalEnergy(const dem::World& w) {
  double e = w.kineticEnergy();
  const Eigen::Vector3d g = w.definition().gravity;
  for (std::size_t b = 0; b < w.bodyCount(); ++b) e -= w.bodyMass(b) * g.dot(w.bodyCentreOfMass(b));
  return e;
}

void settleAndCheck(const dem::BedDef& def, double seconds) {
  dem::World world = dem::makeBoxBed(def);
  const double e0 = mechanicalEnergy(world);
  double previous = e0, eMin = e0, worstRise = 0;
  const int samples = 100;
  for (int k = 0; k < samples; ++k) {
    world.runUntil([](const dem::World&) { return false; }, seconds / samples);
    const double e = mechanicalEnergy(world);
    worstRise = std::max(worstRise, e - previous);
    previous = e;
    eMin = std::min(eMin, e);
  }
  // Energy lost overall, and between samples (every 1 % of the run) it never rises by more than
  // 0.1 % of the energy dissipated: contacts store and release elastic energy that E does not
  // count, which is the only allowed source of a rise.
  const double lost = e0 - previous;
  INFO("initial " << e0 << " J, final " << previous << " J, largest rise between samples " << worstRise << " J");
  CHECK(lost > 0.5 * (e0 - eMin));
  CHECK(worstRise <= 1e-3 * lost);
  CHECK(world.kineticEnergy() < 1e-3 * lost);
  // Every sphere stays inside the box (walls 0..5: -x, +x, -y, +y, -z, +z).
  const Eigen::Vector3d lo(world.wallPlane(0).point.x(), world.wallPlane(2).point.y(), world.wallPlane(4).point.z());
  const Eigen::Vector3d hi(world.wallPlane(1).point.x(), world.wallPlane(3).point.y(), world.wallPlane(5).point.z());
  std::size_t outside = 0;
  for (std::size_t s = 0; s < world.sphereCount(); ++s) {
    const Eigen::Vector3d x = world.spherePosition(s);
    if ((x.array() < lo.array()).any() || (x.array() > hi.array()).any()) ++outside;
  }
  CHECK(outside == 0);
}

}  // namespace

TEST_CASE("dem settling: a sphere bed in a box loses energy monotonically and keeps every sphere") {
  dem::BedDef def;
  def.bodies = 400;
  def.spheresPerClump = 1;
  def.initialSpeed = 0.3;
  settleAndCheck(def, 0.6);
}

TEST_CASE("dem settling: a bed of 4-sphere clumps in a box loses energy monotonically and keeps every sphere") {
  dem::BedDef def;
  def.bodies = 100;
  def.spheresPerClump = 4;
  def.radius = 2e-3;
  def.initialSpeed = 0.3;
  settleAndCheck(def, 0.6);
}
