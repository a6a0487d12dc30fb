#pragma once

#include <string>
#include <vector>

// Verification cases of the solver against analytic results (Chung & Ooi 2011 style), shared by
// the tests (tests/dem/verification_test.cpp) and `repose verify`. Each case builds its own
// small World, runs it and compares what it measured with theory.
namespace repose::dem {

/// One measured-vs-expected comparison.
struct VerificationCheck {
  std::string name;      ///< case, e.g. "normal impact, sphere-sphere"
  std::string quantity;  ///< what is compared, with unit, e.g. "max overlap [m]"
  double measured = 0;
  double expected = 0;
  double tolerance = 0;  ///< relative to |expected|; absolute when expected is 0
  bool pass = false;
};

/// Builds a check and sets pass from the tolerance rule above.
VerificationCheck makeCheck(std::string name, std::string quantity, double measured, double expected, double tolerance);

/// (1) Elastic normal impact of two identical spheres: max overlap, max force, contact duration
/// against Hertz theory, within 1 %.
std::vector<VerificationCheck> verifyNormalImpactSpheres();
/// (2) Elastic normal impact of a sphere on a plane at 0.2, 1 and 3 m/s, same checks.
std::vector<VerificationCheck> verifySpherePlaneImpact();
/// (3) Rebound restitution equals the input e = 0.2, 0.41, 0.7, 0.9 within 1 %.
std::vector<VerificationCheck> verifyRestitution();
/// (4) Oblique elastic impact on a plane in the gross-sliding regime: contact-point tangential
/// restitution, rebound spin and rebound angle against rigid-body impulse theory, within 1 %.
std::vector<VerificationCheck> verifyObliqueImpact();
/// Rolling friction type A: a rolling sphere decelerates at 5/7 μr g and stops without reversing.
std::vector<VerificationCheck> verifyRollingFriction();
/// A torque-free asymmetric clump: relative drift of energy and angular momentum ≤ 1e-6 over
/// 1e5 steps.
std::vector<VerificationCheck> verifyFreeClumpRotation();
/// Clump mass properties against closed forms: a sphere, two overlapping spheres (lens formula).
std::vector<VerificationCheck> verifyMassProperties();

/// All of the above, in this order.
std::vector<VerificationCheck> runVerification();

}  // namespace repose::dem
