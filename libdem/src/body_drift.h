// One body's part of a step's first phase: the first half kick, the drift, the rotation, the
// sphere positions and the skin test. Shared by the drift pass (integrator.cpp) and the contact
// pass, which drifts a body on into the next step as soon as it has taken its second half kick
// (forces.cpp, World::advance).
#pragma once

#include <cstdint>

#include "small_angle.h"
#include "world_impl.h"

namespace repose::dem {

namespace drift_detail {

// Rotation about principal axis K by the angle φ = h L_K / I_K: the body turns by +φ, the body
// components of L by −φ. Only the half angle's sine and cosine are evaluated; those of φ follow.
// The five turns of a drift are one chain of dependent operations. With the axis a template
// argument and q r written out for r = (cos φ/2, sin φ/2 e_K), L and q stay in registers through
// the chain instead of going through memory at each indexed access. Each term left out of the
// product is an exact zero, so the bits are those of Eigen's full product.
template <int K>
[[gnu::always_inline]] inline void rotateAbout(double h, Eigen::Quaterniond& q, Eigen::Vector3d& lBody,
                                               const Eigen::Vector3d& invI) {
  const SinCos half = sinCos(0.5 * h * lBody[K] * invI[K]);
  const double c = half.cos * half.cos - half.sin * half.sin, s = 2 * half.sin * half.cos;
  constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
  const double la = lBody[a], lb = lBody[b];
  lBody[a] = c * la + s * lb;
  lBody[b] = -s * la + c * lb;
  const double qw = q.w(), qk = q.vec()[K], qa = q.vec()[a], qb = q.vec()[b];
  q.w() = qw * half.cos - qk * half.sin;
  q.vec()[K] = qk * half.cos + qw * half.sin;
  q.vec()[a] = qa * half.cos + qb * half.sin;
  q.vec()[b] = qb * half.cos - qa * half.sin;
}

// A single sphere's orientation after a drift by h at the constant ω = L / I: one exact rotation by
// |ω| h about ω̂ (WorldDef::sphereOrientation; no force depends on it).
inline Eigen::Quaterniond rotateSingleSphere(const Eigen::Quaterniond& q, double h, const Eigen::Vector3d& w,
                                             bool renormalise) {
  const Eigen::Vector3d halfAngle = 0.5 * h * w;
  const CosSinc cs = cosSinc(halfAngle.squaredNorm());
  Eigen::Quaterniond r;
  r.w() = cs.cos;
  r.vec() = cs.sinc * halfAngle;
  Eigen::Quaterniond turned = r * q;
  // r is a unit quaternion to rounding: renormalising every 256 steps keeps |q| − 1 at rounding
  // level and takes a square root and a division out of this path.
  if (renormalise) turned.normalize();
  return turned;
}

}  // namespace drift_detail

inline World::Impl::DriftStep World::Impl::driftStep(std::int64_t stepIndex) const {
  // (skin / 2)²: a sphere moved that far needs a new list. The quaternions of single spheres, where
  // they are integrated (WorldDef::sphereOrientation), are renormalised every 256th step.
  return {dt, 0.25 * skin * skin, (stepIndex & 255) == 0};
}

inline bool World::Impl::driftSphere(std::size_t b, const DriftStep& d, double invI, const Eigen::Vector3d& v,
                                     const Eigen::Vector3d& L) {
  // A single sphere sits at its centre of mass, so neither its position nor the physics depends on
  // the orientation: its rotation matrix is not kept (world_impl.h), and the orientation itself
  // only on request.
  const Eigen::Vector3d x = bodies.x[b] + d.h * v;
  const Eigen::Vector3d w = L * invI;
  if (def.sphereOrientation) bodies.q[b] = drift_detail::rotateSingleSphere(bodies.q[b], d.h, w, d.renormalise);
  bodies.v[b] = v;
  bodies.L[b] = L;
  bodies.x[b] = x;
  bodies.w[b] = w;
  bodies.spin[b] = spinRate(w);
  const std::uint32_t s = bodies.firstSphere[b];
  spheres.x[s] = x;
  return (x - spheres.xRef[s]).squaredNorm() > d.limit;
}

inline bool World::Impl::kickAndDriftSphere(std::size_t b, const DriftStep& d, const BodyConstants& k,
                                            const Eigen::Vector3d& force, const Eigen::Vector3d& torque,
                                            bool& unstableBody) {
  // halfKick, updateSpin, unstable and driftBody, operation for operation (the same bits), on
  // local copies: stored through vectors of doubles, v, L and ω would otherwise be stored and
  // reloaded between them.
  const double invI = k.invInertia[0];
  Eigen::Vector3d v = bodies.v[b] + (0.5 * dt * k.invMass) * force;
  Eigen::Vector3d L = bodies.L[b] + (0.5 * dt) * torque;
  unstableBody = unstable(v, L * invI);
  v += (0.5 * d.h * k.invMass) * force;
  L += (0.5 * d.h) * torque;
  return driftSphere(b, d, invI, v, L);
}

inline bool World::Impl::driftBody(std::size_t b, const DriftStep& d, const BodyConstants& constants,
                                   const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  const double h = d.h;
  const Eigen::Vector3d& invI = constants.invInertia;
  if (constants.isotropic)  // halfKick on local copies, then the drift
    return driftSphere(b, d, invI[0], bodies.v[b] + (0.5 * h * constants.invMass) * force,
                       bodies.L[b] + (0.5 * h) * torque);
  halfKick(b, h, constants, force, torque);
  const Eigen::Vector3d x = bodies.x[b] + h * bodies.v[b];
  bodies.x[b] = x;
  const std::uint32_t s0 = bodies.firstSphere[b];
  Eigen::Quaterniond q = bodies.q[b];
  Eigen::Vector3d lBody = bodies.rot[b].transpose() * bodies.L[b];
  drift_detail::rotateAbout<0>(0.5 * h, q, lBody, invI);
  drift_detail::rotateAbout<1>(0.5 * h, q, lBody, invI);
  drift_detail::rotateAbout<2>(h, q, lBody, invI);
  drift_detail::rotateAbout<1>(0.5 * h, q, lBody, invI);
  drift_detail::rotateAbout<0>(0.5 * h, q, lBody, invI);
  q.normalize();
  bodies.q[b] = q;
  const Eigen::Matrix3d rot = q.toRotationMatrix();
  bodies.rot[b] = rot;
  bodies.w[b] = rot * lBody.cwiseProduct(invI);
  updateSpinRate(b);
  const std::uint32_t s1 = s0 + bodies.sphereCount[b];
  bool far = false;
  for (std::uint32_t s = s0; s < s1; ++s) {
    const Eigen::Vector3d xs = x + rot * spheres.offset[s];
    spheres.x[s] = xs;
    far = far || (xs - spheres.xRef[s]).squaredNorm() > d.limit;
  }
  return far;
}

}  // namespace repose::dem
