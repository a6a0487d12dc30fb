#include <cmath>

#include "repose/dem/verification.h"

namespace repose::dem {

VerificationCheck makeCheck(std::string name, std::string quantity, double measured, double expected,
                            double tolerance) {
  const double scale = expected == 0 ? 1.0 : std::abs(expected);
  const bool pass = std::isfinite(measured) && std::abs(measured - expected) <= tolerance * scale;
  return {std::move(name), std::move(quantity), measured, expected, tolerance, pass};
}

std::vector<VerificationCheck> runVerification() {
  std::vector<VerificationCheck> all;
  for (auto* c : {verifyNormalImpactSpheres, verifySpherePlaneImpact, verifyRestitution, verifyObliqueImpact,
                  verifyRollingFriction, verifyFreeClumpRotation, verifyMassProperties}) {
    auto part = c();
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

}  // namespace repose::dem
