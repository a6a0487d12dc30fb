// The tangential spring turned into the new tangent plane at its length (contact/mindlin.h): the
// series that replaces the square root for small turns must give the closed form to rounding.
#include <cmath>
#include <random>

#include <doctest/doctest.h>
#include <Eigen/Geometry>

#include "contact/mindlin.h"

using namespace repose;

namespace {

// A spring in the old tangent plane (normal n0) and the normal after a turn by `angle` about a
// random axis in that plane.
struct Turn {
  Eigen::Vector3d spring, normal;
};

Turn randomTurn(std::mt19937_64& rng, double angle) {
  std::normal_distribution<double> g;
  const Eigen::Vector3d n0 = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  Eigen::Vector3d s = Eigen::Vector3d(g(rng), g(rng), g(rng));
  s -= s.dot(n0) * n0;
  s *= 1e-5 / s.norm();  // a spring of 10 µm
  const Eigen::Vector3d axis = n0.cross(Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
  const Eigen::Vector3d n = Eigen::AngleAxisd(angle, axis) * n0;
  return {s, n.normalized()};
}

}  // namespace

TEST_CASE("dem tangent plane: the spring keeps its length and leaves the normal, for small and large turns") {
  std::mt19937_64 rng(11);
  int cases = 0;
  for (const double angle : {1e-9, 3e-8, 1e-6, 3e-5, 9e-4, 1.1e-3, 1e-2, 0.3}) {
    for (int k = 0; k < 200; ++k) {
      const Turn t = randomTurn(rng, angle);
      Eigen::Vector3d s = t.spring;
      dem::contact::projectToTangentPlane(s, t.normal);
      // The closed form in long double: the length restored by √(before / after).
      const long double before = static_cast<long double>(t.spring.squaredNorm());
      const long double along = static_cast<long double>(t.spring.dot(t.normal));
      const long double after = before - along * along;
      const long double factor = std::sqrt(before / after);
      for (int a = 0; a < 3; ++a) {
        const long double exact =
            factor * (static_cast<long double>(t.spring[a]) - along * static_cast<long double>(t.normal[a]));
        CHECK(std::abs(static_cast<long double>(s[a]) - exact) <= 4e-16L * std::sqrt(before));
      }
      CHECK(std::abs(s.norm() - t.spring.norm()) <= 4e-16 * t.spring.norm());
      CHECK(std::abs(s.dot(t.normal)) <= 4e-16 * t.spring.norm());
      ++cases;
    }
  }
  CHECK(cases == 1600);
}

TEST_CASE("dem tangent plane: a zero spring stays zero") {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  dem::contact::projectToTangentPlane(s, Eigen::Vector3d::UnitZ());
  CHECK(s == Eigen::Vector3d::Zero());
}
