#pragma once

#include <cmath>

namespace repose::dem::contact {

/// Hertz normal contact (DESIGN.md; the paper's Eq. 2 with "δn²" corrected to δn^(3/2)).
struct HertzNormal {
  double force;      ///< Elastic normal force F_n = 4/3 E* √R* δ^(3/2) [N], repulsive.
  double stiffness;  ///< Normal contact stiffness S_n = 2 E* √(R* δ) [N/m].
};

inline HertzNormal hertzNormal(double eStar, double rStar, double overlap) {
  const double a = std::sqrt(rStar * overlap);  // contact radius
  return {4.0 / 3.0 * eStar * a * overlap, 2 * eStar * a};
}

}  // namespace repose::dem::contact
