// The orifice plate, the floor of a discharge container: away from its hole it is a plane (the
// same bits), over the hole a sphere falls freely, its rim deflects a sphere that brushes it, it
// holds from below too, and it survives a restart.
#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <doctest/doctest.h>

#include "repose/dem/world.h"

using namespace repose;

namespace {

constexpr double kRadius = 3e-3;

struct OneBall {
  dem::World world;
  dem::MaterialId seed = 0, steel = 0;
  dem::ClumpTypeId ball = 0;
  explicit OneBall(const dem::WorldDef& def = {}) : world(def) {
    seed = world.addMaterial({8.4e6, 0.35, 461.5});
    steel = world.addMaterial({8.2e10, 0.28, 7850});
    world.setPairProperties(seed, steel, {0.49, 0.4, 0.05});
    ball = world.addClumpType({{Eigen::Vector3d::Zero()}, {kRadius}}, seed);
  }
};

void runFor(dem::World& w, double seconds) {
  w.runUntil([](const dem::World&) { return false; }, seconds);
}

}  // namespace

TEST_CASE("dem orifice plate: away from the hole a ball lands and rests as on a plane, bit for bit") {
  OneBall plane, plate;
  plane.world.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), plane.steel});
  plate.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), 0.01, plate.steel});
  for (auto* w : {&plane.world, &plate.world}) w->addClump(0, dem::Pose{Eigen::Vector3d(0.03, 0.01, 0.02)});
  runFor(plane.world, 0.3);
  runFor(plate.world, 0.3);
  CHECK(plate.world.stateHash() == plane.world.stateHash());
  CHECK(plate.world.spherePosition(0).z() == doctest::Approx(kRadius).epsilon(0.01));
  CHECK(plate.world.wallKind(0) == dem::World::WallKind::orificePlate);
  CHECK(plate.world.wallOrificePlate(0).holeRadius == 0.01);
}

TEST_CASE("dem orifice plate: a ball over the hole falls through it freely") {
  OneBall b;
  b.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), 3 * kRadius, b.steel});
  b.world.addClump(b.ball, dem::Pose{Eigen::Vector3d(0, 0, 0.02)});
  runFor(b.world, 0.1);
  const double t = b.world.time(), g = 9.81;
  CHECK(b.world.spherePosition(0).z() == doctest::Approx(0.02 - 0.5 * g * t * t).epsilon(1e-3));
  CHECK(b.world.bodyVelocity(0).z() == doctest::Approx(-g * t).epsilon(1e-3));
  CHECK(std::abs(b.world.bodyVelocity(0).x()) < 1e-12);
}

TEST_CASE("dem orifice plate: the hole's rim pushes a ball that brushes it away from the rim") {
  // The hole (radius 2 r) is twice as wide as the ball, which falls 1.1 r off the axis towards
  // +x: it brushes the rim at +x and leaves the hole moving towards −x, below the plate.
  OneBall b;
  b.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), 2 * kRadius, b.steel});
  b.world.addClump(b.ball, dem::Pose{Eigen::Vector3d(1.1 * kRadius, 0, 0.01)});
  runFor(b.world, 0.08);
  CHECK(b.world.spherePosition(0).z() < -0.005);
  CHECK(b.world.bodyVelocity(0).x() < -1e-3);
  // A static touch worked by hand, without gravity: the ball's centre 0.7 r inside the hole's
  // rim (at 1.5 r) and 0.7 r above the plate, 0.99 r from the nearest rim point (1.5 r, 0, 0):
  // the force points from that point to the centre, 45° up towards the axis.
  dem::WorldDef still;
  still.gravity = Eigen::Vector3d::Zero();
  OneBall s(still);
  s.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), 1.5 * kRadius, s.steel});
  s.world.addClump(s.ball, dem::Pose{Eigen::Vector3d(0.8 * kRadius, 0, 0.7 * kRadius)});
  s.world.step();
  const Eigen::Vector3d f = s.world.bodyForce(0);
  CHECK(f.norm() > 0);
  CHECK(f.x() == doctest::Approx(-f.z()).epsilon(1e-6));
  CHECK(f.z() > 0);
  CHECK(std::abs(f.y()) < 1e-12 * f.norm());
}

TEST_CASE("dem orifice plate: it holds a ball from below as from above") {
  dem::WorldDef up;
  up.gravity = Eigen::Vector3d(0, 0, 9.81);  // "falling" upwards onto the plate's underside
  OneBall b(up);
  b.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), 0.01, b.steel});
  b.world.addClump(b.ball, dem::Pose{Eigen::Vector3d(0.03, 0, -0.02)});
  runFor(b.world, 0.3);
  CHECK(b.world.spherePosition(0).z() == doctest::Approx(-kRadius).epsilon(0.01));
}

TEST_CASE("dem orifice plate: bad plates are refused, and a plate survives a restart") {
  OneBall b;
  CHECK_THROWS_WITH_AS(b.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), 0, b.steel}),
                       doctest::Contains("hole radius must be > 0"), std::invalid_argument);
  CHECK_THROWS_AS(b.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.01, b.steel}),
                  std::invalid_argument);
  CHECK_THROWS_AS(b.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), 0.01, 9}),
                  std::invalid_argument);
  const auto plate = b.world.addOrificePlate({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2), 0.004, b.steel});
  CHECK(b.world.wallOrificePlate(plate).normal.z() == doctest::Approx(1.0));
  CHECK_THROWS_AS(b.world.wallPlane(plate), std::invalid_argument);
  CHECK_THROWS_AS(b.world.wallCylinder(plate), std::invalid_argument);
  b.world.addClump(b.ball, dem::Pose{Eigen::Vector3d(0.0045, 0, 0.01)});  // lands across the rim
  runFor(b.world, 0.05);
  const auto file = std::filesystem::temp_directory_path() / ("repose-orifice-" + std::to_string(::getpid()) + ".rst");
  b.world.saveRestart(file.string());
  dem::World resumed = dem::World::loadRestart(file.string());
  std::filesystem::remove(file);
  CHECK(resumed.wallKind(plate) == dem::World::WallKind::orificePlate);
  CHECK(resumed.wallOrificePlate(plate).holeRadius == 0.004);
  runFor(b.world, 0.05);
  runFor(resumed, 0.05);
  CHECK(resumed.stateHash() == b.world.stateHash());
}
