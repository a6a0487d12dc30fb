// The analytic verification cases (libdem/src/verification/*), one test each; `repose verify`
// runs the same code.
#include <cmath>

#include <doctest/doctest.h>

#include "repose/dem/verification.h"

using namespace repose;

namespace {

void requireAll(const std::vector<dem::VerificationCheck>& checks, std::size_t expectedCount) {
  REQUIRE(checks.size() == expectedCount);
  for (const auto& c : checks) {
    INFO(c.name << ": " << c.quantity << " measured " << c.measured << " expected " << c.expected << " tolerance "
                << c.tolerance);
    CHECK(c.pass);
  }
}

}  // namespace

TEST_CASE("dem verify: elastic normal impact of two spheres matches Hertz (overlap, force, duration)") {
  requireAll(dem::verifyNormalImpactSpheres(), 3);
}

TEST_CASE("dem verify: elastic sphere-on-plane impact matches Hertz at 0.2, 1 and 3 m/s") {
  requireAll(dem::verifySpherePlaneImpact(), 9);
}

TEST_CASE("dem verify: rebound restitution equals the input for e = 0.2, 0.41, 0.7, 0.9") {
  requireAll(dem::verifyRestitution(), 4);
}

TEST_CASE("dem verify: oblique impact in the sliding regime matches impulse theory") {
  requireAll(dem::verifyObliqueImpact(), 12);
}

TEST_CASE("dem verify: type A rolling friction decelerates at 5/7 mu_r g and never reverses") {
  requireAll(dem::verifyRollingFriction(), 3);
}

TEST_CASE("dem verify: torque-free asymmetric clump conserves energy and angular momentum") {
  requireAll(dem::verifyFreeClumpRotation(), 2);
}

TEST_CASE("dem verify: clump mass properties match the sphere and lens closed forms") {
  requireAll(dem::verifyMassProperties(), 7);
}

TEST_CASE("dem verify: a check fails outside its tolerance and handles expected 0 as absolute") {
  CHECK(dem::makeCheck("a", "q", 1.009, 1.0, 0.01).pass);
  CHECK_FALSE(dem::makeCheck("a", "q", 1.011, 1.0, 0.01).pass);
  CHECK(dem::makeCheck("a", "q", 5e-7, 0.0, 1e-6).pass);
  CHECK_FALSE(dem::makeCheck("a", "q", 2e-6, 0.0, 1e-6).pass);
  CHECK_FALSE(dem::makeCheck("a", "q", std::nan(""), 0.0, 1e-6).pass);
}
