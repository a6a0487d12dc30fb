#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace repose::dem::contact {

/// EDEM rolling friction "type A" (constant directional torque), DESIGN.md / paper Eq. 11:
/// T_i = −μr |F_n| r_i ω̂_i, with ω_i the body's own angular velocity and r_i the distance from
/// the contact point to the body's centre of mass. Guard: the magnitude is capped at
/// I_min |ω| / Δt, the torque that would stop the rotation within this step, so the model can
/// never reverse a rotation. `rate` = |ω| and `invRate` = 1 / |ω| come with the body (0 for
/// ω = 0): every contact of the body shares them.
inline Eigen::Vector3d rollingTypeA(double mu, double normalForce, double leverArm, const Eigen::Vector3d& omega,
                                    double rate, double invRate, double minInertiaOverDt) {
  if (rate == 0 || mu == 0) return Eigen::Vector3d::Zero();
  const double magnitude = std::min(mu * normalForce * leverArm, minInertiaOverDt * rate);
  return (-magnitude * invRate) * omega;
}

}  // namespace repose::dem::contact
