#pragma once

#include <cmath>

#include <Eigen/Core>

namespace repose::dem::contact {

/// Elastic-plastic spring-dashpot rolling resistance, Ai et al. (2011) model C (their §2.4):
/// spring k_r = 2.25 S_n μr² R_r² with R_r = R*; incremental spring torque
/// M^k ← M^k − k_r Δθ_r, Δθ_r = ω_r Δt, ω_r the relative rolling velocity (ω_i − ω_j in the
/// tangent plane); |M^k| ≤ M_m = μr R_r F_n (full mobilisation); viscous part
/// M^d = −η_r 2√(I_r k_r) ω_r while the spring is below the limit, none at full mobilisation
/// (Ai's f = 0). I_r = (1/(I_i + m_i r_i²) + 1/(I_j + m_j r_j²))⁻¹. Returns the torque on i
/// (j receives the opposite); `spring` is M^k, kept in the tangent plane by the caller.
inline Eigen::Vector3d rollingTypeC(Eigen::Vector3d& spring, const Eigen::Vector3d& omegaRolling, double dt, double mu,
                                    double rr, double normalStiffness, double normalForce, double inertiaRolling,
                                    double dampingRatio) {
  if (mu == 0) {
    spring.setZero();
    return Eigen::Vector3d::Zero();
  }
  const double kr = 2.25 * normalStiffness * mu * mu * rr * rr;
  spring -= kr * dt * omegaRolling;
  const double limit = mu * rr * normalForce;
  const double m = spring.norm();
  if (m >= limit) {
    if (m > 0) spring *= limit / m;
    return spring;
  }
  return spring - dampingRatio * 2 * std::sqrt(inertiaRolling * kr) * omegaRolling;
}

}  // namespace repose::dem::contact
