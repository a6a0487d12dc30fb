#pragma once

#include <algorithm>

#include <Eigen/Core>

#include "contact/damping.h"
#include "contact/hertz.h"
#include "contact/mindlin.h"
#include "contact/models.h"
#include "contact/rolling_type_a.h"
#include "contact/rolling_type_c.h"
#include "material_table.h"

namespace repose::dem::contact {

/// Geometry and kinematics of one contact between sphere i and partner j (a sphere or a wall).
struct Contact {
  Eigen::Vector3d n;                        ///< unit normal from i to j
  double overlap;                           ///< δn > 0 [m]
  Eigen::Vector3d vRel;                     ///< velocity of i's material point at the contact minus j's [m/s]
  double rStar, mStar;                      ///< reduced radius [m] and mass [kg]
  double leverI, leverJ;                    ///< contact point to body centre of mass [m] (leverJ unused for walls)
  Eigen::Vector3d omegaI, omegaJ;           ///< body angular velocities [rad/s] (omegaJ of a wall: 0)
  double rateI, invRateI, rateJ, invRateJ;  ///< |ω| and 1 / |ω| of the bodies (type A; 0 for ω = 0)
  double inertiaOverDtI, inertiaOverDtJ;    ///< smallest principal moment / Δt (type A guard)
  double rollingInertia;                    ///< I_r of Ai et al. (type C)
  bool wall;                                ///< j is a wall: no torque on j
};

/// Per-contact history: the tangential spring δt. The type C rolling spring torque, the only
/// other state a contact keeps, is stored apart and only under type C: the other models would
/// otherwise carry 24 unused bytes per listed pair and wall slot through every step.
struct History {
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
};

struct Result {
  Eigen::Vector3d force;     ///< on i (j gets −force) [N]
  Eigen::Vector3d rollingI;  ///< rolling torque on body i [N m]
  Eigen::Vector3d rollingJ;  ///< rolling torque on body j [N m]
};

/// The contact law of DESIGN.md, sub-models chosen by `m`; `rollingSpring` is the contact's type C
/// rolling spring torque (read only under type C). Always inlined into the two contact loops: the
/// call overhead and the lost common subexpressions cost a third of the loop.
[[gnu::always_inline]] inline Result contactForce(const Model& m, const PairConstants& pair, const Contact& c,
                                                  History& history, Eigen::Vector3d* rollingSpring, double dt) {
  // Local copies: the history is stored once at the end, and a store through a double reference
  // could otherwise alias the pair constants, making the compiler reload them after each one.
  const PairConstants p = pair;
  History h = history;
  // a = √(R* δ) is shared by S_n = 2E*a, S_t = 8G*a and, via √a, by both damping coefficients
  // √(S m*) = √(2E*) √m* √a (paper Eq. 3–8).
  const double a = std::sqrt(c.rStar * c.overlap);
  const HertzNormal hz{4.0 / 3.0 * p.eStar * a * c.overlap, 2 * p.eStar * a};
  const double vn = c.vRel.dot(c.n);  // > 0 approaching
  const double dampingScale = m.damping == Damping::restitution ? std::sqrt(c.mStar * a) : 0.0;
  const double cn = dampingCoefficientScaled(p.beta, p.sqrt2EStar, dampingScale);
  // Total normal force, kept tensile at the end of the contact: restitution is then exact.
  const double fn = hz.force + cn * vn;
  const double fnLimit = std::max(fn, 0.0);  // Coulomb and rolling limits use the compressive part
  Result r{-fn * c.n, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (m.tangential != Tangential::none) {
    if (m.tangential == Tangential::mindlin)
      projectToTangentPlane(h.spring, c.n);
    else
      dropNormalPart(h.spring, c.n);
    const Eigen::Vector3d vt = c.vRel - vn * c.n;
    const double st = 8 * p.gStar * a;  // mindlinStiffness
    const double ct = dampingCoefficientScaled(p.beta, p.sqrt8GStar, dampingScale);
    r.force += mindlinForce(h.spring, vt, dt, st, ct, p.muStatic * fnLimit);
  }
  if (m.rolling == Rolling::typeA) {
    r.rollingI = rollingTypeA(p.muRolling, fnLimit, c.leverI, c.omegaI, c.rateI, c.invRateI, c.inertiaOverDtI);
    if (!c.wall)
      r.rollingJ = rollingTypeA(p.muRolling, fnLimit, c.leverJ, c.omegaJ, c.rateJ, c.invRateJ, c.inertiaOverDtJ);
  } else if (m.rolling == Rolling::typeC) {
    Eigen::Vector3d spring = *rollingSpring;
    projectToTangentPlane(spring, c.n);
    Eigen::Vector3d wr = c.omegaI - c.omegaJ;
    wr -= wr.dot(c.n) * c.n;
    r.rollingI = rollingTypeC(spring, wr, dt, p.muRolling, c.rStar, hz.stiffness, fnLimit, c.rollingInertia,
                              m.rollingDampingRatio);
    r.rollingJ = -r.rollingI;
    *rollingSpring = spring;
  }
  history = h;
  return r;
}

}  // namespace repose::dem::contact
