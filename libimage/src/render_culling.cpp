#include "render_culling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace repose::image::detail {

void cullHiddenSpheres(Camera& c) {
  if (c.perspective || c.spheres.empty()) return;
  // Cells of about half the median outline radius: small spheres still cover whole cells.
  std::vector<float> radii;
  radii.reserve(c.spheres.size());
  for (const auto& s : c.spheres) radii.push_back(s.r);
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  const double cell = std::max(2.0, std::floor(0.5 * radii[radii.size() / 2] * c.scale));
  const int nx = static_cast<int>(std::ceil(c.width / cell)), ny = static_cast<int>(std::ceil(c.height / cell));
  // Per cell: the depth [mm] behind which everything is hidden (+inf: not covered yet).
  std::vector<float> covered(static_cast<std::size_t>(nx) * ny, std::numeric_limits<float>::infinity());

  std::vector<ViewSphere> kept;
  kept.reserve(c.spheres.size());
  for (const auto& s : c.spheres) {
    const double cx = c.principalColumn + c.scale * s.x, cy = c.principalRow - c.scale * s.y, r = c.scale * s.r;
    const int i0 = std::max(0, static_cast<int>(std::floor((cx - r) / cell)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor((cx + r) / cell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((cy - r) / cell)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor((cy + r) / cell)));
    if (i0 > i1 || j0 > j1) continue;  // wholly outside the image
    const float front = s.z - s.r;
    bool hidden = true;
    for (int j = j0; j <= j1 && hidden; ++j)
      for (int i = i0; i <= i1 && hidden; ++i) hidden = covered[static_cast<std::size_t>(j) * nx + i] < front;
    if (hidden) continue;
    kept.push_back(s);
    // Cells wholly inside the outline (with half a pixel to spare for the shader's float
    // rounding): the sphere's surface there is nearer than its centre.
    const double inner = r - 0.5, r2 = inner * inner;
    if (inner <= 0) continue;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double dx = std::max(std::abs(i * cell - cx), std::abs((i + 1) * cell - cx));
        const double dy = std::max(std::abs(j * cell - cy), std::abs((j + 1) * cell - cy));
        if (dx * dx + dy * dy > r2) continue;
        float& d = covered[static_cast<std::size_t>(j) * nx + i];
        d = std::min(d, s.z);
      }
  }
  c.spheres = std::move(kept);
}

}  // namespace repose::image::detail
