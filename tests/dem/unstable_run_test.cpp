// The instability guard's exception: a type of its own whose fields let a caller name its own
// settings, while what() keeps naming the WorldDef fields.
#include <string>

#include <doctest/doctest.h>

#include "repose/dem/world.h"

using namespace repose;

TEST_CASE("dem world: an unstable run throws UnstableRunError with the cause, the step, the time and the step size") {
  // Body 0 passes maxSpeed in its first step of 0.1 ms.
  dem::WorldDef def;
  def.maxSpeed = 1;
  def.gravity.setZero();
  def.timeStep = 1e-4;
  dem::World w(def);
  const auto m = w.addMaterial({});
  const auto t = w.addClumpType({{Eigen::Vector3d::Zero()}, {1e-3}}, m);
  w.addClump(t, dem::Pose{Eigen::Vector3d(0.5, 0.5, 0.5)});
  w.setBodyVelocity(0, {2, 0, 0}, Eigen::Vector3d::Zero());
  bool thrown = false;
  try {
    w.advance(10);
  } catch (const dem::UnstableRunError& e) {
    thrown = true;
    CHECK(e.step == 1);
    CHECK(e.timeStep == 1e-4);
    CHECK(e.time == doctest::Approx(1e-4));
    CHECK(e.cause == "body 0 moves at 2 m/s (limit 1 m/s)");
    // A caller that does not know the type still gets the whole message.
    const std::string what = e.what();
    CHECK(what.find(e.cause) != std::string::npos);
    CHECK(what.find("WorldDef::timeStep or rayleighFraction") != std::string::npos);
  }
  CHECK(thrown);
}
