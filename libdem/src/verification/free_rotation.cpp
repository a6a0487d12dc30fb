// A torque-free asymmetric clump spinning in space: kinetic energy and angular momentum must
// not drift (the rotation integrator, integrator.cpp).
#include <cmath>

#include "verification/common.h"

namespace repose::dem {

std::vector<VerificationCheck> verifyFreeClumpRotation() {
  WorldDef def;
  def.gravity.setZero();
  World world(def);
  const MaterialId m = world.addMaterial({8.4e6, 0.35, 461.5});
  const ClumpShape shape{{{0, 0, 0}, {3e-3, 0, 0}, {0, 2.5e-3, 1e-3}}, {2e-3, 1.5e-3, 1.2e-3}};
  const ClumpTypeId type = world.addClumpType(shape, m);
  world.addClump(type, ClumpInit{{Eigen::Vector3d(0.01, 0.02, 0.03),
                                  Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()))},
                                 Eigen::Vector3d(0.1, 0, 0),
                                 Eigen::Vector3d(30, -20, 45)});
  const double e0 = world.kineticEnergy();
  const Eigen::Vector3d l0 = world.bodyAngularMomentum(0);
  double maxEnergyDrift = 0, maxMomentumDrift = 0;
  for (int k = 0; k < 100000; ++k) {
    world.step();
    maxEnergyDrift = std::max(maxEnergyDrift, std::abs(world.kineticEnergy() - e0) / e0);
    maxMomentumDrift = std::max(maxMomentumDrift, (world.bodyAngularMomentum(0) - l0).norm() / l0.norm());
  }
  const char* name = "torque-free asymmetric clump, 1e5 steps";
  return {makeCheck(name, "max relative energy drift", maxEnergyDrift, 0.0, 1e-6),
          makeCheck(name, "max relative angular momentum drift", maxMomentumDrift, 0.0, 1e-6)};
}

}  // namespace repose::dem
