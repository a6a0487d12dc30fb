// Chung & Ooi (2011) test 4 style: oblique elastic impact of an alumina sphere on a plane.
// In the gross-sliding regime, tan θ > 7/2 μ (1 + e), rigid-body impulse theory gives (solid
// sphere, I = 2/5 m R², normal impulse (1 + e) m v_n, tangential impulse μ (1 + e) m v_n):
//   contact-point tangential restitution  e_t = 1 − 7/2 μ (1 + e) v_n / v_t
//   rebound spin                          ω'  = 5/2 μ (1 + e) v_n / R
//   rebound angle                         tan θ' = (v_t − μ (1 + e) v_n) / (e v_n)
#include <cmath>
#include <cstdio>

#include "verification/common.h"

namespace repose::dem {

std::vector<VerificationCheck> verifyObliqueImpact() {
  const MaterialDef alumina = verification::fromYoung(3.8e11, 0.23, 4000);
  const double radius = 2.55e-3, vn = 3.9, mu = 0.092, e = 1.0;
  const double mass = alumina.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  const verification::HertzImpact h =
      verification::hertzImpact(verification::effectiveModulus(alumina, alumina), radius, mass, vn);
  std::vector<VerificationCheck> out;
  for (double angleDeg : {45.0, 60.0, 75.0, 85.0}) {
    const double vt = vn * std::tan(angleDeg * M_PI / 180);
    WorldDef def;
    def.gravity.setZero();
    def.timeStep = h.duration / 2000;
    def.contact.rolling = "none";
    World world(def);
    const MaterialId a = world.addMaterial(alumina);
    world.setPairProperties(a, a, {e, mu, 0.0});
    const ClumpTypeId sphere = world.addClumpType({{Eigen::Vector3d::Zero()}, {radius}}, a);
    world.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), a});
    world.addClump(sphere,
                   ClumpInit{{Eigen::Vector3d(0, 0, radius + vn * h.duration / 20)}, Eigen::Vector3d(vt, 0, -vn)});
    verification::recordImpact(world, [radius](const World& w) { return radius - w.spherePosition(0).z(); });
    const Eigen::Vector3d v = world.bodyVelocity(0), w = world.bodyAngularVelocity(0);
    const double impulse = mu * (1 + e) * vn;
    char name[64];
    std::snprintf(name, sizeof name, "oblique impact, sliding (%.0f deg)", angleDeg);
    out.push_back(makeCheck(name, "tangential restitution (contact point)", (v.x() - radius * w.y()) / vt,
                            1 - 3.5 * impulse / vt, 0.01));
    out.push_back(makeCheck(name, "rebound spin [rad/s]", w.y(), 2.5 * impulse / radius, 0.01));
    out.push_back(makeCheck(name, "rebound angle [deg]", std::atan2(v.x(), v.z()) * 180 / M_PI,
                            std::atan((vt - impulse) / (e * vn)) * 180 / M_PI, 0.01));
  }
  return out;
}

}  // namespace repose::dem
