#pragma once

#include <cmath>

#include <Eigen/Core>

namespace repose::dem::contact {

/// Tangential stiffness S_t = 8 G* √(R* δ) [N/m] (DESIGN.md; paper Eq. 7).
inline double mindlinStiffness(double gStar, double rStar, double overlap) {
  return 8 * gStar * std::sqrt(rStar * overlap);
}

/// Turns the stored tangential spring into the current tangent plane, keeping its length
/// (the contact frame rotates with the pair).
inline void projectToTangentPlane(Eigen::Vector3d& spring, const Eigen::Vector3d& n) {
  const double before = spring.squaredNorm();
  if (before == 0) return;
  const double along = spring.dot(n);
  spring -= along * n;
  // The length is restored by the factor √(before / after) = (1 − x)^(−1/2), x = along² / before,
  // at most the square of the angle the frame turned by since the last step, which is small. For
  // x < 1e-6 the series 1 + x/2 + 3x²/8 leaves out less than 4e-19, far below rounding, and saves
  // the square root on the contact's critical path: 3–4 % of the 1-thread sphere lift
  // (docs/PERFORMANCE.md, "The 1-thread sphere step"; tests/dem/tangent_plane_test.cpp).
  const double x = along * along / before;
  if (x < 1e-6) {
    spring *= 1 + x * (0.5 + 0.375 * x);
    return;
  }
  const double after = spring.squaredNorm();
  if (after > 0) spring *= std::sqrt(before / after);
}

/// The stored tangential spring's component along the new normal dropped, its length not restored
/// (LIGGGHTS' tangential_model history, "rotate shear displacements"): a square root and a division
/// less per contact than projectToTangentPlane; the spring loses the part of its length that the
/// frame's turn in one step moves out of the plane, O(|Δn|²) per step.
inline void dropNormalPart(Eigen::Vector3d& spring, const Eigen::Vector3d& n) {
  spring -= spring.dot(n) * n;
}

/// No-slip Mindlin spring with history and Coulomb limit. `spring` is δt, the accumulated
/// tangential displacement of i relative to j; vt the tangential relative velocity of i's contact
/// point. Returns the tangential force on i: F_t = −S_t δt − c_t v_t; when |F_t| exceeds
/// μ F_n it is scaled back to μ F_n and the spring set to match (δt = −F_t / S_t), so the next
/// step starts from the limit.
inline Eigen::Vector3d mindlinForce(Eigen::Vector3d& spring, const Eigen::Vector3d& vt, double dt, double stiffness,
                                    double damping, double limit) {
  spring += vt * dt;
  Eigen::Vector3d f = -stiffness * spring - damping * vt;
  const double f2 = f.squaredNorm();
  if (f2 > limit * limit) {
    f *= limit / std::sqrt(f2);
    spring = stiffness > 0 ? Eigen::Vector3d(f * (-1 / stiffness)) : Eigen::Vector3d::Zero();
  }
  return f;
}

}  // namespace repose::dem::contact
