#pragma once

#include <cmath>

namespace repose::dem::contact {

/// β = ln e / √(ln² e + π²) (DESIGN.md; paper Eq. 6); β ≤ 0, 0 for e = 1.
inline double dampingBeta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + M_PI * M_PI);
}

/// Viscous coefficient c = −2√(5/6) β √(S m*) ≥ 0 [N s/m] (paper Eq. 5 and 8): the damping force
/// on a sphere is −c v_rel, opposing its relative velocity. With this c the Hertz contact returns
/// the input restitution exactly (as long as the tensile end of the force is kept, docs/DEM.md).
inline double dampingCoefficient(double beta, double stiffness, double reducedMass) {
  return -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(stiffness * reducedMass);
}

/// The same with the square roots factored: √(S m*) = √(k E) · √(m* √(R* δ)) where S = k E √(R* δ),
/// `sqrtModulus` = √(k E) from the pair table and `scale` = √(m* √(R* δ)) from the contact.
inline double dampingCoefficientScaled(double beta, double sqrtModulus, double scale) {
  return -2 * std::sqrt(5.0 / 6.0) * beta * sqrtModulus * scale;
}

}  // namespace repose::dem::contact
