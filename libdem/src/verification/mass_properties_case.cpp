// Mass properties of clumps by numerical integration against closed forms.
#include <cmath>

#include "repose/dem/mass_properties.h"
#include "verification/common.h"

namespace repose::dem {

std::vector<VerificationCheck> verifyMassProperties() {
  std::vector<VerificationCheck> out;
  const double rho = 1000;
  {
    const double r = 2e-3;
    const MassProperties p = computeMassProperties({{Eigen::Vector3d(1e-3, -2e-3, 5e-4)}, {r}}, rho);
    const double v = 4.0 / 3.0 * M_PI * r * r * r;
    const char* name = "mass properties, sphere";
    out.push_back(makeCheck(name, "volume [m^3]", p.volume, v, 1e-3));
    out.push_back(
        makeCheck(name, "smallest principal moment [kg m^2]", p.principalMoments[0], 0.4 * rho * v * r * r, 1e-3));
    out.push_back(
        makeCheck(name, "largest principal moment [kg m^2]", p.principalMoments[2], 0.4 * rho * v * r * r, 1e-3));
  }
  {
    // Two overlapping spheres on the x axis: union = both − lens. The lens is two caps cut by the
    // plane at x_p = (d² − r2² + r1²) / (2d) from the first centre.
    const double r1 = 2e-3, r2 = 1.5e-3, d = 2.5e-3;
    const MassProperties p =
        computeMassProperties({{Eigen::Vector3d::Zero(), Eigen::Vector3d(d, 0, 0)}, {r1, r2}}, rho);
    const double v1 = 4.0 / 3.0 * M_PI * r1 * r1 * r1, v2 = 4.0 / 3.0 * M_PI * r2 * r2 * r2;
    const double lens = M_PI * std::pow(r1 + r2 - d, 2) *
                        (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
    const double xp = (d * d - r2 * r2 + r1 * r1) / (2 * d);
    const double h1 = r1 - xp, h2 = r2 - (d - xp);
    auto capVolume = [](double r, double h) { return M_PI * h * h * (3 * r - h) / 3; };
    auto capCentroid = [](double r, double h) { return 3 * std::pow(2 * r - h, 2) / (4 * (3 * r - h)); };
    const double c1 = capVolume(r1, h1), c2 = capVolume(r2, h2);
    const double lensMoment = c1 * capCentroid(r1, h1) + c2 * (d - capCentroid(r2, h2));
    const double volume = v1 + v2 - lens;
    const char* name = "mass properties, two overlapping spheres";
    out.push_back(makeCheck(name, "lens volume (caps) [m^3]", c1 + c2, lens, 1e-9));
    out.push_back(makeCheck(name, "volume [m^3]", p.volume, volume, 1e-3));
    out.push_back(makeCheck(name, "centre of mass x [m]", p.centreOfMass.x(), (v2 * d - lensMoment) / volume, 1e-3));
    // The symmetry axis is principal: the first principal axis (smallest moment) is ±x.
    out.push_back(makeCheck(name, "|principal axis 1 · x|", std::abs(p.principalAxes.col(0).x()), 1.0, 1e-6));
  }
  return out;
}

}  // namespace repose::dem
