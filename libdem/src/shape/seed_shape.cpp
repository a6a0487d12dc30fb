#include "repose/dem/seed_shape.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace repose::dem {

namespace {

// B(s; a, b) = s^a (1 − s)^b normalised to 1 at its peak s* = a / (a + b).
double betaProfile(double s, double a, double b) {
  if (s <= 0 || s >= 1) return 0;
  const double peak = a / (a + b);
  return std::pow(s / peak, a) * std::pow((1 - s) / (1 - peak), b);
}

}  // namespace

void validate(const SeedShapeDef& def) {
  auto require = [](double value, const char* name) {
    if (!(value > 0) || !std::isfinite(value))
      throw std::invalid_argument(std::string("seed shape: ") + name + " must be > 0 (got " + std::to_string(value) +
                                  ")");
  };
  require(def.length, "length");
  require(def.width, "width");
  require(def.thickness, "thickness");
  require(def.sectionExponent, "cross-section exponent");
  require(def.widthBluntExponent, "width blunt-end exponent");
  require(def.widthTipExponent, "width tip exponent");
  require(def.thicknessBluntExponent, "thickness blunt-end exponent");
  require(def.thicknessTipExponent, "thickness tip exponent");
}

double seedWidthAt(const SeedShapeDef& def, double s) {
  return def.width * betaProfile(s, def.widthBluntExponent, def.widthTipExponent);
}

double seedThicknessAt(const SeedShapeDef& def, double s) {
  return def.thickness * betaProfile(s, def.thicknessBluntExponent, def.thicknessTipExponent);
}

bool seedContains(const SeedShapeDef& def, const Eigen::Vector3d& p) {
  const double s = p.x() / def.length + 0.5;
  const double w = seedWidthAt(def, s), t = seedThicknessAt(def, s);
  if (w <= 0 || t <= 0) return false;
  const double u = std::abs(2 * p.y() / w), v = std::abs(2 * p.z() / t);
  if (u > 1 || v > 1) return false;
  return std::pow(u, def.sectionExponent) + std::pow(v, def.sectionExponent) <= 1;
}

double seedVolume(const SeedShapeDef& def) {
  validate(def);
  const double p = def.sectionExponent;
  // Area of |y/a|^p + |z/b|^p ≤ 1 is 4ab Γ(1 + 1/p)² / Γ(1 + 2/p); here a = w/2, b = t/2.
  const double kappa = std::exp(2 * std::lgamma(1 + 1 / p) - std::lgamma(1 + 2 / p));
  // Midpoint rule after s = u² near the blunt end and s = 1 − u² near the tip would be tidier; the
  // profiles' root-type end behaviour is integrable and 200 000 midpoints give < 1e-6 relative error.
  constexpr int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) / n;
    sum += seedWidthAt(def, s) * seedThicknessAt(def, s);
  }
  return def.length * kappa * sum / n;
}

double seedVolumeEq1(double length, double width, double thickness) {
  // Wang et al. 2022, eq. 1.
  return std::numbers::pi * width * thickness * length * length / (12 * length - 6 * std::sqrt(width * thickness));
}

}  // namespace repose::dem
