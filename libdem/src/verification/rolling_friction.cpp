// Rolling friction type A: a sphere rolling without slip on a plane under a constant resisting
// torque μr N R decelerates at a = μr N R² / (I + m R²) = 5/7 μr g (solid sphere), then stops
// without turning back (the guard of rolling_type_a.h).
#include <algorithm>
#include <cmath>

#include "verification/common.h"

namespace repose::dem {

std::vector<VerificationCheck> verifyRollingFriction() {
  const MaterialDef seed{8.4e6, 0.35, 461.5};
  const MaterialDef steel{8.2e10, 0.28, 7850};
  const double radius = 0.005, v0 = 0.3, muR = 0.1, g = 9.81;
  WorldDef def;
  def.gravity = {0, 0, -g};
  World world(def);
  const MaterialId a = world.addMaterial(seed), s = world.addMaterial(steel);
  world.setPairProperties(a, s, {0.5, 0.5, muR});
  const ClumpTypeId sphere = world.addClumpType({{Eigen::Vector3d::Zero()}, {radius}}, a);
  world.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), s});
  // Start at the static overlap, rolling: v = ω R.
  const double mass = seed.density * 4.0 / 3.0 * M_PI * std::pow(radius, 3);
  const double eStar = verification::effectiveModulus(seed, steel);
  const double overlap = std::pow(mass * g / (4.0 / 3.0 * eStar * std::sqrt(radius)), 2.0 / 3.0);
  world.addClump(sphere, ClumpInit{{Eigen::Vector3d(0, 0, radius - overlap)},
                                   Eigen::Vector3d(v0, 0, 0),
                                   Eigen::Vector3d(0, v0 / radius, 0)});
  const double expected = 5.0 / 7.0 * muR * g;
  const double t1 = 0.05, t2 = 0.3, tEnd = 1.5 * v0 / expected;
  double v1 = 0, v2 = 0, minSpin = 1e300;
  bool stopped = false;
  while (world.time() < tEnd) {
    world.step();
    const double t = world.time();
    if (v1 == 0 && t >= t1) v1 = world.bodyVelocity(0).x();
    if (v2 == 0 && t >= t2) v2 = world.bodyVelocity(0).x();
    if (t > 1.1 * v0 / expected) stopped = true;
    if (stopped) minSpin = std::min(minSpin, world.bodyAngularVelocity(0).y());
  }
  std::vector<VerificationCheck> out;
  const char* name = "rolling friction type A, sphere on plane";
  out.push_back(makeCheck(name, "deceleration [m/s^2]", (v1 - v2) / (t2 - t1), expected, 0.01));
  // After the stop: no reversed spin beyond 0.1 % of the initial spin, and at rest.
  out.push_back(
      makeCheck(name, "reversed spin after stop / initial spin", std::max(0.0, -minSpin) * radius / v0, 0.0, 1e-3));
  out.push_back(
      makeCheck(name, "speed after stop / initial speed", std::abs(world.bodyVelocity(0).x()) / v0, 0.0, 1e-3));
  return out;
}

}  // namespace repose::dem
