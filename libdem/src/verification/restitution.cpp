// Chung & Ooi (2011) test 3 style: the rebound restitution equals the input coefficient.
#include <cmath>
#include <cstdio>

#include "verification/common.h"

namespace repose::dem {

std::vector<VerificationCheck> verifyRestitution() {
  // The paper's seed material (G 8.4 MPa, ν 0.35, ρ 461.5 kg/m³), r = 3 mm, on a steel plane at 1 m/s.
  const MaterialDef seed{8.4e6, 0.35, 461.5};
  const MaterialDef steel{8.2e10, 0.28, 7850};
  const double radius = 0.003, speed = 1.0;
  const double mass = seed.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  const verification::HertzImpact h =
      verification::hertzImpact(verification::effectiveModulus(seed, steel), radius, mass, speed);
  std::vector<VerificationCheck> out;
  for (double e : {0.2, 0.41, 0.7, 0.9}) {
    WorldDef def;
    def.gravity.setZero();
    def.timeStep = h.duration / 1000;
    def.contact.rolling = "none";
    World world(def);
    const MaterialId a = world.addMaterial(seed), s = world.addMaterial(steel);
    world.setPairProperties(a, s, {e, 0.5, 0.0});
    const ClumpTypeId sphere = world.addClumpType({{Eigen::Vector3d::Zero()}, {radius}}, a);
    world.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), s});
    world.addClump(sphere, ClumpInit{{Eigen::Vector3d(0, 0, radius + 1e-5)}, Eigen::Vector3d(0, 0, -speed)});
    verification::recordImpact(world, [radius](const World& w) { return radius - w.spherePosition(0).z(); });
    char name[64];
    std::snprintf(name, sizeof name, "restitution, sphere on plane (e = %.2f)", e);
    out.push_back(makeCheck(name, "rebound / impact speed", world.bodyVelocity(0).z() / speed, e, 0.01));
  }
  return out;
}

}  // namespace repose::dem
