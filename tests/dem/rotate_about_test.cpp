// One turn of the clump drift (body_drift.h): the product q r is written out for a rotation r about
// one principal axis. It must give the bits of Eigen's full quaternion product, whose zero terms it
// leaves out, for every axis and for angles on both sides of sinCos's series switch.
#include <random>

#include <doctest/doctest.h>

#include "body_drift.h"

using namespace repose;

namespace {

template <int K>
void checkAgainstFullProduct(std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(-1, 1), inertia(0.5, 2);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Quaterniond q0 =
        Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random)).normalized();
    const Eigen::Vector3d l0(unit(random), unit(random), unit(random));
    const Eigen::Vector3d invI(inertia(random), inertia(random), inertia(random));
    // h spans turns from 1e-6 rad (the common case) to about 0.3 rad (libm's sin and cos).
    const double h = std::pow(10.0, -6 + 5.5 * (0.5 + 0.5 * unit(random)));

    Eigen::Quaterniond q = q0;
    Eigen::Vector3d l = l0;
    dem::drift_detail::rotateAbout<K>(h, q, l, invI);

    const dem::SinCos half = dem::sinCos(0.5 * h * l0[K] * invI[K]);
    Eigen::Quaterniond r(half.cos, 0, 0, 0);
    r.vec()[K] = half.sin;
    const Eigen::Quaterniond expected = q0 * r;
    CHECK(q.w() == expected.w());
    CHECK(q.x() == expected.x());
    CHECK(q.y() == expected.y());
    CHECK(q.z() == expected.z());
    CHECK(l[K] == l0[K]);  // a turn about K leaves L's K component alone
    CHECK(l.norm() == doctest::Approx(l0.norm()).epsilon(1e-14));
  }
}

}  // namespace

TEST_CASE("rotateAbout: the written-out product gives the bits of Eigen's full product about each axis") {
  std::mt19937_64 random(20261221);
  checkAgainstFullProduct<0>(random);
  checkAgainstFullProduct<1>(random);
  checkAgainstFullProduct<2>(random);
}
