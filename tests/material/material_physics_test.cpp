#include <cmath>
#include <numbers>
#include <stdexcept>

#include <doctest/doctest.h>

#include "material_physics.h"

using namespace repose::cli;

TEST_CASE("material: eq. 1 seed volume against hand values") {
  // L = W = T = d: π d⁴ / (12 d − 6 d) = π d³ / 6, the sphere of diameter d.
  CHECK(seedVolumeMm3(2, 2, 2) == doctest::Approx(4.0 / 3.0 * std::numbers::pi).epsilon(1e-12));
  // SH361's mean axes: √(9.30 · 4.64) = 6.56902, 12 · 22.34 − 6 · 6.56902 = 228.66588,
  // π · 9.30 · 4.64 · 22.34² = 67658.5 → 295.88 mm³ (the mean volume, 299.55, is larger: V is convex).
  CHECK(seedVolumeMm3(22.34, 9.30, 4.64) == doctest::Approx(295.88).epsilon(2e-5));
  CHECK_THROWS_WITH_AS(seedVolumeMm3(0, 1, 1), "length out of range: 0", std::invalid_argument);
}

TEST_CASE("material: eq. 13 radii of curvature of a seed between plates") {
  // (4.64²/4 + 9.30²/4)/4.64 = 27.0049/4.64; (4.64²/4 + 22.34²/4)/4.64 = 130.1513/4.64.
  const auto c = seedContactCurvature(22.34, 9.30, 4.64);
  CHECK(c.minRadiusMm == doctest::Approx(5.82002).epsilon(1e-5));
  CHECK(c.maxRadiusMm == doctest::Approx(28.04985).epsilon(1e-5));
  CHECK(c.cosTheta == doctest::Approx(0.65633).epsilon(1e-4));
  CHECK(seedContactCurvature(5, 5, 5).cosTheta == doctest::Approx(0));
  CHECK_THROWS_AS(seedContactCurvature(5, 6, 4), std::invalid_argument);
}

TEST_CASE("material: Hertz ellipse reproduces Timoshenko and Goodier's table of m and n") {
  // Theory of Elasticity (1951), §140: coefficients of the contact semi-axes against
  // θ = acos((B − A)/(A + B)), printed to 3 decimals. Hertz's and Timoshenko's hand-computed
  // tables carry errors in the last digit (Cooper 1968 lists some), hence the 0.003 tolerance.
  struct Entry {
    double thetaDeg, m, n;
  };
  const Entry table[] = {{30, 2.731, 0.493}, {35, 2.397, 0.530}, {40, 2.136, 0.567}, {45, 1.926, 0.604},
                         {50, 1.754, 0.641}, {55, 1.611, 0.678}, {60, 1.486, 0.717}, {65, 1.378, 0.759},
                         {70, 1.284, 0.802}, {75, 1.202, 0.846}, {80, 1.128, 0.893}, {85, 1.061, 0.944},
                         {90, 1.000, 1.000}};
  for (const auto& e : table) {
    CAPTURE(e.thetaDeg);
    const auto h = hertzEllipse(std::cos(e.thetaDeg * std::numbers::pi / 180));
    CHECK(std::abs(h.m - e.m) < 0.003);
    CHECK(std::abs(h.n - e.n) < 0.003);
  }
}

namespace {

// Complete elliptic integrals by composite Simpson quadrature over φ ∈ [0, π/2], written
// independently of GSL to cross-check the solution.
template <class F>
double simpsonQuarterTurn(F&& f) {
  const int n = 20000;
  const double h = std::numbers::pi / 2 / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) s += ((i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2)) * f(i * h);
  return s * h / 3;
}
double quadK(double e) {
  return simpsonQuarterTurn([e](double phi) { return 1 / std::sqrt(1 - e * e * std::sin(phi) * std::sin(phi)); });
}
double quadE(double e) {
  return simpsonQuarterTurn([e](double phi) { return std::sqrt(1 - e * e * std::sin(phi) * std::sin(phi)); });
}

}  // namespace

TEST_CASE("material: K_U from GSL matches an independent quadrature and the sphere limit") {
  // Sphere: K(0) = E(0) = π/2, b/a = 1, K_U = (π/2)^(2/3) = 1.35128.
  CHECK(hertzEllipse(0).ku == doctest::Approx(std::pow(std::numbers::pi / 2, 2.0 / 3.0)).epsilon(1e-12));
  for (double c : {0.1, 0.3, 0.5, 0.656, 0.8, 0.95}) {
    CAPTURE(c);
    const auto h = hertzEllipse(c);
    const double K = quadK(h.eccentricity), E = quadE(h.eccentricity), q = h.axisRatio;
    CHECK((E / (q * q) - K) / (K - E) == doctest::Approx((1 + c) / (1 - c)).epsilon(1e-6));
    CHECK(h.ku == doctest::Approx(K * std::cbrt(q * q) / std::cbrt(E)).epsilon(1e-8));
  }
  // K_U falls as the contact becomes more elongated.
  CHECK(hertzEllipse(0.9).ku < hertzEllipse(0.5).ku);
  CHECK_THROWS_WITH_AS(hertzEllipse(1.0), doctest::Contains("cos θ of the contact ellipse (from the seed's length"),
                       std::invalid_argument);
}

TEST_CASE("material: eq. 12 on a sphere agrees with the exact Hertz deformation") {
  // A sphere of radius R between two plates: each contact approaches by (9F²/(16 E*² R))^(1/3),
  // E* = E/(1 − ν²). Eq. 12's 0.338 is 3/(2π√2) = 0.33762 rounded, so it returns E × 1.00113.
  const double E = 20.0, nu = 0.35, R = 5.0, F = 30.0;
  const double eStar = E / (1 - nu * nu);
  const double d = 2 * std::cbrt(9 * F * F / (16 * eStar * eStar * R));
  const double fromEq12 = hertzYoungsModulusMpa(F, d, nu, seedContactCurvature(2 * R, 2 * R, 2 * R));
  // The sphere's arc radius from eq. 13 is ((2R/2)² + (2R/2)²)/(2R) = R.
  CHECK(fromEq12 == doctest::Approx(E * 0.338 / (3 / (2 * std::numbers::pi * std::sqrt(2.0)))).epsilon(1e-9));
  CHECK_THROWS_WITH_AS(hertzYoungsModulusMpa(F, -0.1, nu, seedContactCurvature(10, 10, 10)),
                       "deformation out of range: -0.1", std::invalid_argument);
}

TEST_CASE("material: eq. 14, eq. 15, tan of the incline and immersion density") {
  CHECK(shearModulus(22.69, 0.35) == doctest::Approx(8.4037).epsilon(1e-4));  // Table 2: 8.40
  CHECK(restitutionFromDrop(170, 0.41 * 0.41 * 170) == doctest::Approx(0.41));
  CHECK(restitutionFromDrop(170, 170) == doctest::Approx(1));
  CHECK_THROWS_WITH_AS(restitutionFromDrop(170, 171), "rebound height out of range: 171", std::invalid_argument);
  CHECK(staticFrictionFromAngle(45) == doctest::Approx(1));
  CHECK(staticFrictionFromAngle(23.75) == doctest::Approx(0.44004).epsilon(1e-4));
  CHECK_THROWS_AS(staticFrictionFromAngle(90), std::invalid_argument);
  CHECK(immersionDensityKgM3(11.538, 25.0) == doctest::Approx(461.52));
}

namespace {

// K(e) and E(e) of modulus e = √(1 − q²) by the arithmetic–geometric mean (Abramowitz &
// Stegun 17.6.3–17.6.4): K = π / (2 M(1, q)), E = K (1 − Σₙ 2ⁿ⁻¹ cₙ²) with c₀ = e and
// cₙ₊₁ = (aₙ − bₙ)/2. Neither GSL nor quadrature: a third, independent evaluation.
struct EllipticPair {
  double K, E;
};
EllipticPair agmElliptic(double q) {
  double a = 1, b = q, c = std::sqrt(1 - q * q), weight = 0.5, sum = 0.5 * c * c;
  for (int n = 1; n <= 40; ++n) {  // quadratic convergence: the last terms add nothing
    c = (a - b) / 2;
    const double mean = (a + b) / 2;
    b = std::sqrt(a * b);
    a = mean;
    weight *= 2;
    sum += weight * c * c;
  }
  const double K = std::numbers::pi / (2 * a);
  return {K, K * (1 - sum)};
}

// K_U = K q^(2/3) / E^(1/3) with q from B/A = (E/q² − K)/(K − E) by plain bisection, so that
// neither GSL's integrals nor its root finder enter.
double agmKu(double cosTheta) {
  const double target = (1 + cosTheta) / (1 - cosTheta);
  double lo = 1e-9, hi = 1 - 1e-9;  // B/A falls from +∞ to 1 as q rises from 0 to 1
  for (int i = 0; i < 200; ++i) {
    const double q = (lo + hi) / 2;
    const auto [K, E] = agmElliptic(q);
    ((E / (q * q) - K) / (K - E) > target ? lo : hi) = q;
  }
  const double q = (lo + hi) / 2;
  const auto [K, E] = agmElliptic(q);
  return K * std::cbrt(q * q) / std::cbrt(E);
}

}  // namespace

TEST_CASE("material: K_U agrees with an AGM evaluation, the elongated limit and the table in the docs") {
  // 1. Independent evaluation (AGM + bisection) at the cos θ of the table in docs/MATERIAL.md
  //    and at SH361's mean seed. GSL and the AGM are both good to ~1e-15 and the roots are
  //    found to ~1e-14, so 1e-10 leaves room for round-off only; a wrong formula misses by > 1e-4.
  for (double c : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.656, 0.7, 0.8, 0.9, 0.95, 0.99, 0.999}) {
    CAPTURE(c);
    CHECK(hertzEllipse(c).ku == doctest::Approx(agmKu(c)).epsilon(1e-10));
  }
  // 2. The table docs/MATERIAL.md prints (4 decimals): each entry within half a unit of its
  //    last digit of the independent value.
  const double docTable[][2] = {{0, 1.3513},   {0.1, 1.3483}, {0.2, 1.3391},  {0.3, 1.3232},
                                {0.4, 1.2997}, {0.5, 1.2670}, {0.6, 1.2222},  {0.7, 1.1602},
                                {0.8, 1.0700}, {0.9, 0.9188}, {0.95, 0.7799}, {0.99, 0.5188}};
  for (const auto& row : docTable) {
    const double c = row[0], ku = row[1];  // not a structured binding: clang 14 cannot capture one
    CAPTURE(c);
    const double independent = c == 0 ? std::pow(std::numbers::pi / 2, 2.0 / 3.0) : agmKu(c);
    CHECK(std::abs(ku - independent) <= 0.5e-4 + 1e-12);
  }
  // 3. The elongated limit cos θ → 1 (q = b/a → 0): K ≈ ln(4/q), E ≈ 1 (A&S 17.3.26, 17.3.36)
  //    give B/A ≈ 1 / (q² (ln(4/q) − 1)) and K_U ≈ ln(4/q) q^(2/3). The neglected terms are of
  //    relative order q² ln(4/q), which bounds the difference.
  for (double c : {0.999, 0.9999}) {
    CAPTURE(c);
    const double ratio = (1 + c) / (1 - c);
    double q = 0.01;
    for (int i = 0; i < 100; ++i) q = 1 / std::sqrt(ratio * (std::log(4 / q) - 1));
    const double asymptotic = std::log(4 / q) * std::cbrt(q * q);
    const double ku = hertzEllipse(c).ku;
    CHECK(std::abs(ku - asymptotic) / ku < q * q * std::log(4 / q));
  }
}
