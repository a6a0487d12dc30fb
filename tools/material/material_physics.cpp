#include "material_physics.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_mode.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_ellint.h>

namespace repose::cli {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The message names the quantity as the seed-test tables do, not the function that checks it.
void require(bool ok, const char* what, double value) {
  if (!ok) throw std::invalid_argument(std::string(what) + " out of range: " + num(value));
}

constexpr double kPi = std::numbers::pi;

// Complete elliptic integrals of the first and second kind of modulus e (GSL's argument is
// the modulus k, not the parameter m = k²).
double ellipticK(double e) {
  return gsl_sf_ellint_Kcomp(e, GSL_PREC_DOUBLE);
}
double ellipticE(double e) {
  return gsl_sf_ellint_Ecomp(e, GSL_PREC_DOUBLE);
}

// B/A of the Hertz ellipse with axis ratio q = b/a (Timoshenko & Goodier §140; Johnson,
// Contact Mechanics, eq. 4.39): (E/q² − K) / (K − E), which falls from +∞ at q → 0 to 1 at q = 1.
double curvatureRatio(double q) {
  const double e = std::sqrt(1 - q * q);
  const double k = ellipticK(e), E = ellipticE(e);
  return (E / (q * q) - k) / (k - E);
}

struct RatioTarget {
  double ratio;
};

double ratioResidual(double q, void* params) {
  return curvatureRatio(q) - static_cast<RatioTarget*>(params)->ratio;
}

// Axis ratio b/a whose curvature ratio is B/A, by Brent's method on q in (0, 1).
double axisRatioFor(double ratio) {
  if (ratio - 1 < 1e-9) return 1.0;  // a sphere: K − E vanishes, the ratio is 1 in the limit
  RatioTarget target{ratio};
  gsl_function f{&ratioResidual, &target};
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  // The residual is finite on [1e-6, 1 − 1e-6]: at q = 1 − 1e-6, B/A − 1 ≈ 3e-6 (series
  // B/A ≈ 1 + 3(1 − q)), so ratios closer to 1 are resolved by the linearised form below.
  const double lo = 1e-6, hi = 1 - 1e-6;
  if (ratio < curvatureRatio(hi)) {
    gsl_root_fsolver_free(solver);
    return 1 - (ratio - 1) / 3;
  }
  gsl_root_fsolver_set(solver, &f, lo, hi);
  double q = 0.5;
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(solver);
    q = gsl_root_fsolver_root(solver);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver), 0, 1e-14) ==
        GSL_SUCCESS)
      break;
  }
  gsl_root_fsolver_free(solver);
  return q;
}

}  // namespace

double seedVolumeMm3(double L, double W, double T) {
  require(L > 0, "length", L);
  require(W > 0, "width", W);
  require(T > 0, "thickness", T);
  const double denominator = 12 * L - 6 * std::sqrt(W * T);
  require(denominator > 0, "width × thickness (larger than 4 L²)", W * T);
  return kPi * W * T * L * L / denominator;  // Wang et al. 2022, eq. 1
}

ContactCurvature seedContactCurvature(double L, double W, double T) {
  require(T > 0, "thickness", T);
  require(W >= T, "width (less than the thickness)", W);
  require(L >= W, "length (less than the width)", L);
  const auto arcRadius = [T](double chord) { return (T * T / 4 + chord * chord / 4) / T; };  // eq. 13
  ContactCurvature c;
  c.minRadiusMm = arcRadius(W);
  c.maxRadiusMm = arcRadius(L);
  c.cosTheta = (c.maxRadiusMm - c.minRadiusMm) / (c.maxRadiusMm + c.minRadiusMm);
  return c;
}

HertzEllipse hertzEllipse(double cosTheta) {
  require(cosTheta >= 0 && cosTheta <= 0.9999,
          "cos θ of the contact ellipse (from the seed's length and width; the Hertz solution needs 0 to 0.9999)",
          cosTheta);
  HertzEllipse h;
  h.axisRatio = axisRatioFor((1 + cosTheta) / (1 - cosTheta));
  const double q = h.axisRatio;
  h.eccentricity = std::sqrt(1 - q * q);
  const double k = ellipticK(h.eccentricity), E = ellipticE(h.eccentricity);
  h.m = std::cbrt(2 * E / (kPi * q * q));
  h.n = h.m * q;
  // Approach at one contact δ = K(e) (b/a)^(2/3) E(e)^(−1/3) (A + B)^(1/3) (3F / (2π E*))^(2/3)
  // (from Johnson eq. 4.39–4.41); ASAE S368.4 calls the shape factor K_U.
  h.ku = k * std::cbrt(q * q) / std::cbrt(E);
  return h;
}

double hertzYoungsModulusMpa(double F, double d, double nu, const ContactCurvature& c) {
  require(F > 0, "load", F);
  require(d > 0, "deformation", d);
  require(nu > -1 && nu < 0.5, "Poisson ratio", nu);
  require(c.minRadiusMm > 0 && c.maxRadiusMm >= c.minRadiusMm, "radius of curvature", c.minRadiusMm);
  const double ku = hertzEllipse(c.cosTheta).ku;
  const double curvature = std::cbrt(1 / c.minRadiusMm + 1 / c.maxRadiusMm);
  // Wang et al. 2022, eq. 12 (ASAE S368.4 with equal upper and lower contacts)
  return 0.338 * F * (1 - nu * nu) / std::pow(d, 1.5) * std::pow(2 * ku * curvature, 1.5);
}

double shearModulus(double E, double nu) {
  require(E > 0, "Young's modulus", E);
  require(nu > -1 && nu < 0.5, "Poisson ratio", nu);
  return E / (2 * (1 + nu));  // Wang et al. 2022, eq. 14
}

double restitutionFromDrop(double h, double hRebound) {
  require(h > 0, "drop height", h);
  require(hRebound >= 0 && hRebound <= h, "rebound height", hRebound);
  return std::sqrt(hRebound / h);  // Wang et al. 2022, eq. 15
}

double staticFrictionFromAngle(double angleDeg) {
  require(angleDeg >= 0 && angleDeg < 90, "angle", angleDeg);
  return std::tan(angleDeg * kPi / 180);
}

double immersionDensityKgM3(double massG, double volumeCm3) {
  require(massG > 0, "mass", massG);
  require(volumeCm3 > 0, "displaced volume", volumeCm3);
  return massG / volumeCm3 * 1000;  // g/cm³ → kg/m³
}

}  // namespace repose::cli
