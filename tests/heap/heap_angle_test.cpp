#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <doctest/doctest.h>

#include "heap_angle.h"

namespace {

// Spheres packed on a cone of base angle `deg` (apex on the axis), r = 1 mm, on a 1 mm grid:
// the highest sphere top at radius ρ is then the cone surface.
void coneOfSpheres(double leftDeg, double rightDeg, std::vector<Eigen::Vector3d>& c, std::vector<double>& r) {
  const double radius = 1e-3, height = 0.05;
  for (double x = -0.2; x <= 0.2; x += 1e-3)
    for (double y = -0.2; y <= 0.2; y += 1e-3) {
      const double rho = std::hypot(x, y);
      // Left half (x < 0) and right half (x > 0) have their own slopes.
      const double deg = x < 0 ? leftDeg : rightDeg;
      const double surface = height - rho * std::tan(deg * std::numbers::pi / 180);
      if (surface <= radius) continue;
      c.emplace_back(x, y, surface - radius);
      r.push_back(radius);
    }
}

}  // namespace

TEST_CASE("geometric heap angle recovers the base angle of a cone of spheres") {
  std::vector<Eigen::Vector3d> c;
  std::vector<double> r;
  coneOfSpheres(25, 25, c, r);
  const auto a = repose::cli::measureHeapAngle(c, r, {0, 0});
  CHECK(a.meanDeg == doctest::Approx(25).epsilon(0.01));
  CHECK(a.leftDeg == doctest::Approx(25).epsilon(0.01));
  CHECK(a.rightDeg == doctest::Approx(25).epsilon(0.01));
  CHECK(a.heightM == doctest::Approx(0.05).epsilon(1e-3));
  CHECK(a.slices.size() == 8);
  CHECK(a.sdDeg < 0.3);
}

TEST_CASE("geometric heap angle tells the left side from the right") {
  std::vector<Eigen::Vector3d> c;
  std::vector<double> r;
  coneOfSpheres(20, 35, c, r);
  repose::cli::HeapAngleOptions o;
  o.slices = 1;  // one viewing plane, the x-z plane: right is +x, left is −x
  const auto a = repose::cli::measureHeapAngle(c, r, {0, 0}, o);
  CHECK(a.leftDeg == doctest::Approx(20).epsilon(0.015));
  CHECK(a.rightDeg == doctest::Approx(35).epsilon(0.015));
}

TEST_CASE("geometric heap angle refuses a flat layer") {
  std::vector<Eigen::Vector3d> c;
  std::vector<double> r;
  for (int i = 0; i < 50; ++i) {
    c.emplace_back(0.001 * i, 0, 0.001);
    r.push_back(0.001);
  }
  CHECK_THROWS_WITH_AS(repose::cli::measureHeapAngle(c, r, {0, 0}), doctest::Contains("no heap slope"),
                       std::runtime_error);
  CHECK_THROWS_AS(repose::cli::measureHeapAngle(c, r, {0, 0}), repose::cli::TooFewProfilePoints);
}
