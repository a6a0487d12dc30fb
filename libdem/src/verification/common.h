#pragma once

#include <algorithm>
#include <cmath>

#include "repose/dem/verification.h"
#include "repose/dem/world.h"

namespace repose::dem::verification {

/// Hertz theory of an elastic normal impact (Johnson 1985, §11.1).
struct HertzImpact {
  double maxOverlap, maxForce, duration;
};

inline HertzImpact hertzImpact(double eStar, double rStar, double mStar, double speed) {
  const double overlap = std::pow(15 * mStar * speed * speed / (16 * eStar * std::sqrt(rStar)), 0.4);
  // t_c = 2 δmax/v ∫0^1 dx/√(1 − x^{5/2}) = 2 δmax/v · (2/5) B(2/5, 1/2).
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return {overlap, 4.0 / 3.0 * eStar * std::sqrt(rStar) * std::pow(overlap, 1.5), 2 * overlap / speed * 0.4 * beta};
}

inline double effectiveModulus(const MaterialDef& a, const MaterialDef& b) {
  auto e = [](const MaterialDef& m) { return 2 * m.shearModulus * (1 + m.poisson); };
  return 1 / ((1 - a.poisson * a.poisson) / e(a) + (1 - b.poisson * b.poisson) / e(b));
}

/// Material from Young's modulus, as the benchmark papers give it.
inline MaterialDef fromYoung(double youngs, double poisson, double density) {
  return {youngs / (2 * (1 + poisson)), poisson, density};
}

/// What an impact run records: extremes and the duration of the contact.
struct ImpactRecord {
  double maxOverlap = 0, maxForce = 0, duration = 0;
};

/// Steps `world` through one impact of body 0: until `overlap(world)` has become positive and
/// then non-positive again. Records the largest overlap, the largest force on body 0 and the
/// time in contact (whole steps).
template <typename Overlap>
ImpactRecord recordImpact(World& world, Overlap overlap) {
  ImpactRecord r;
  bool started = false;
  for (int k = 0; k < 1000000; ++k) {
    world.step();
    const double d = overlap(world);
    if (d > 0) {
      started = true;
      r.duration += world.timeStep();
      r.maxOverlap = std::max(r.maxOverlap, d);
      r.maxForce = std::max(r.maxForce, world.bodyForce(0).norm());
    } else if (started) {
      break;
    }
  }
  return r;
}

}  // namespace repose::dem::verification
