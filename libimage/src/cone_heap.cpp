#include "repose/image/cone_heap.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace repose::image {

namespace {

constexpr double kPi = std::numbers::pi;

// One half-cone shell: rings of centres at spacing δ along the slope and around the axis, over
// the azimuth range [psi0, psi0 + π] (the half that faces psi0 + π/2).
void addHalfShell(std::vector<Sphere>& out, double angleDeg, double psi0, const ConeHeap& h) {
  const double theta = angleDeg * kPi / 180, r = h.sphereRadiusM, d = h.spacingM;
  const double apexCentre = h.heightM - r / std::cos(theta);  // centre height on the axis
  if (apexCentre < r) return;
  // Rings from the apex down to exactly z = r (the lowest spheres touch the plate), at most δ
  // apart along the slope.
  const double drop = apexCentre - r;
  const int rings = std::max(1, static_cast<int>(std::ceil(drop / (d * std::sin(theta)))));
  for (int i = 0; i <= rings; ++i) {
    const double z = apexCentre - drop * i / rings, rho = (apexCentre - z) / std::tan(theta);
    const int n = std::max(1, static_cast<int>(std::ceil(kPi * rho / d)));
    for (int j = 0; j <= n; ++j) {
      if (rho == 0 && j > 0) break;
      const double psi = psi0 + kPi * j / n;
      out.push_back({rho * std::cos(psi), rho * std::sin(psi), z, r});
    }
  }
}

void addFilling(std::vector<Sphere>& out, const ConeHeap& h) {
  const double r = h.sphereRadiusM, step = 2 * r;
  const double tl = std::tan(h.leftAngleDeg * kPi / 180), tr = std::tan(h.rightAngleDeg * kPi / 180);
  const double cl = r / std::cos(h.leftAngleDeg * kPi / 180), cr = r / std::cos(h.rightAngleDeg * kPi / 180);
  const double reach = h.heightM / std::min(tl, tr);
  const int n = static_cast<int>(reach / step) + 1;
  // Strictly inside the shell's centre surface by one more radius: no sphere pokes through it.
  for (int k = 0; r + k * step < h.heightM; ++k) {
    const double z = r + k * step;
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const double x = i * step, y = j * step, rho = std::hypot(x, y);
        const bool left = x < 0;
        const double top = h.heightM - rho * (left ? tl : tr) - (left ? cl : cr) - r;
        if (z <= top) out.push_back({x, y, z, r});
      }
  }
}

}  // namespace

std::vector<Sphere> coneHeapSpheres(const ConeHeap& h) {
  auto angleOk = [](double a) { return a > 0 && a < 90; };
  if (!angleOk(h.leftAngleDeg) || !angleOk(h.rightAngleDeg))
    throw std::invalid_argument("cone heap: angles must be in (0, 90) deg");
  if (!(h.heightM > 0) || !(h.sphereRadiusM > 0) || !(h.spacingM > 0))
    throw std::invalid_argument("cone heap: height, sphere radius and spacing must be > 0");
  std::vector<Sphere> out;
  addHalfShell(out, h.leftAngleDeg, kPi / 2, h);    // ψ ∈ [π/2, 3π/2]: x ≤ 0
  addHalfShell(out, h.rightAngleDeg, -kPi / 2, h);  // ψ ∈ [−π/2, π/2]: x ≥ 0
  if (h.filled) addFilling(out, h);
  return out;
}

}  // namespace repose::image
