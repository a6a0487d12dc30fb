// Chung & Ooi (2011) tests 1 and 2: elastic normal impact, against Hertz theory.
#include <algorithm>
#include <cmath>
#include <string>

#include "verification/common.h"

namespace repose::dem {

namespace {

using verification::HertzImpact;
using verification::ImpactRecord;

// Elastic contact: e = 1 (no damping), no friction needed.
WorldDef elasticWorld(double dt) {
  WorldDef def;
  def.gravity.setZero();
  def.timeStep = dt;
  def.contact.damping = "none";
  def.contact.rolling = "none";
  return def;
}

void addChecks(std::vector<VerificationCheck>& out, const std::string& name, const ImpactRecord& r,
               const HertzImpact& h) {
  out.push_back(makeCheck(name, "max overlap [m]", r.maxOverlap, h.maxOverlap, 0.01));
  out.push_back(makeCheck(name, "max force [N]", r.maxForce, h.maxForce, 0.01));
  out.push_back(makeCheck(name, "contact duration [s]", r.duration, h.duration, 0.01));
}

}  // namespace

std::vector<VerificationCheck> verifyNormalImpactSpheres() {
  // Test 1: two identical glass spheres, R = 10 mm, approaching at 10 m/s each (20 m/s relative).
  const MaterialDef glass = verification::fromYoung(4.8e10, 0.20, 2800);
  const double radius = 0.010, speed = 10;
  const double mass = glass.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  const HertzImpact h =
      verification::hertzImpact(verification::effectiveModulus(glass, glass), radius / 2, mass / 2, 2 * speed);
  World world(elasticWorld(h.duration / 2000));
  const MaterialId m = world.addMaterial(glass);
  world.setPairProperties(m, m, {1.0, 0.0, 0.0});
  const ClumpTypeId sphere = world.addClumpType({{Eigen::Vector3d::Zero()}, {radius}}, m);
  const double gap = 0.1 * radius;
  world.addClump(sphere, ClumpInit{{Eigen::Vector3d(-radius - gap / 2, 0, 0)}, Eigen::Vector3d(speed, 0, 0)});
  world.addClump(sphere, ClumpInit{{Eigen::Vector3d(radius + gap / 2, 0, 0)}, Eigen::Vector3d(-speed, 0, 0)});
  const ImpactRecord r = verification::recordImpact(
      world, [radius](const World& w) { return 2 * radius - (w.spherePosition(1) - w.spherePosition(0)).norm(); });
  std::vector<VerificationCheck> out;
  addChecks(out, "normal impact, two spheres (glass, 20 m/s)", r, h);
  return out;
}

std::vector<VerificationCheck> verifySpherePlaneImpact() {
  // Test 2: an aluminium-alloy sphere, R = 0.1 m, on a steel plane at several speeds.
  const MaterialDef alloy = verification::fromYoung(7.0e10, 0.33, 2699);
  const MaterialDef steel = verification::fromYoung(2.1e11, 0.28, 7850);
  const double radius = 0.1;
  const double mass = alloy.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  std::vector<VerificationCheck> out;
  for (double speed : {0.2, 1.0, 3.0}) {
    const HertzImpact h = verification::hertzImpact(verification::effectiveModulus(alloy, steel), radius, mass, speed);
    World world(elasticWorld(h.duration / 2000));
    const MaterialId a = world.addMaterial(alloy), s = world.addMaterial(steel);
    world.setPairProperties(a, s, {1.0, 0.0, 0.0});
    const ClumpTypeId sphere = world.addClumpType({{Eigen::Vector3d::Zero()}, {radius}}, a);
    world.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), s});
    world.addClump(sphere,
                   ClumpInit{{Eigen::Vector3d(0, 0, radius + speed * h.duration / 20)}, Eigen::Vector3d(0, 0, -speed)});
    const ImpactRecord r =
        verification::recordImpact(world, [radius](const World& w) { return radius - w.spherePosition(0).z(); });
    char name[96];
    std::snprintf(name, sizeof name, "normal impact, sphere on plane (%.1f m/s)", speed);
    addChecks(out, name, r, h);
  }
  return out;
}

}  // namespace repose::dem
