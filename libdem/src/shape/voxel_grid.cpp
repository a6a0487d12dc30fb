#include "repose/dem/voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace repose::dem {

std::size_t VoxelGrid::insideCount() const {
  return static_cast<std::size_t>(std::count(inside.begin(), inside.end(), 1));
}

double VoxelGrid::insideVolume() const {
  return static_cast<double>(insideCount()) * voxelSize * voxelSize * voxelSize;
}

namespace {

VoxelGrid emptyGrid(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double h, int margin) {
  if (!(h > 0)) throw std::invalid_argument("voxelise: voxel size must be > 0 (got " + std::to_string(h) + ")");
  if (!((upper - lower).minCoeff() > 0)) throw std::invalid_argument("voxelise: empty bounding box");
  if (margin < 1) throw std::invalid_argument("voxelise: margin must be ≥ 1 voxel");
  VoxelGrid g;
  g.voxelSize = h;
  // Whole voxels span [lower, upper], centred on it (so a box whose sides are multiples of h is
  // sampled exactly), with `margin` voxels outside it on every side.
  for (int a = 0; a < 3; ++a) {
    const int span = static_cast<int>(std::ceil((upper[a] - lower[a]) / h - 1e-9));
    g.count[a] = span + 2 * margin;
    g.origin[a] = 0.5 * (lower[a] + upper[a]) - 0.5 * (g.count[a] - 1) * h;
  }
  const double cells = static_cast<double>(g.count.x()) * g.count.y() * g.count.z();
  if (cells > 2e8) throw std::invalid_argument("voxelise: grid of " + std::to_string(cells) + " voxels is too large");
  g.inside.assign(static_cast<std::size_t>(cells), 0);
  return g;
}

// 1-D squared Euclidean distance transform of f (Felzenszwalb & Huttenlocher 2012, Algorithm 1):
// the lower envelope of the parabolas (q − p)² + f[p] over the finite samples p.
void distance1d(const double* f, double* d, int n, int* v, double* z) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto meet = [f](int q, int p) { return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p)); };
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == inf) continue;
    double s = -inf;
    while (k >= 0) {
      s = meet(q, v[k]);
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -inf : s;
    z[k + 1] = inf;
  }
  if (k < 0) {
    std::fill(d, d + n, inf);
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

// Squared distance [voxels²] from every voxel to the nearest voxel whose inside flag equals `feature`.
std::vector<double> squaredDistanceTo(const VoxelGrid& g, std::uint8_t feature) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(g.inside.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = g.inside[i] == feature ? 0.0 : inf;
  const int nx = g.count.x(), ny = g.count.y(), nz = g.count.z();
  const std::size_t strides[3] = {1, static_cast<std::size_t>(nx), static_cast<std::size_t>(nx) * ny};
  const int lengths[3] = {nx, ny, nz};
  for (int axis = 0; axis < 3; ++axis) {
    const int n = lengths[axis];
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;  // the two other axes
    const int na = lengths[a], nb = lengths[b];
#pragma omp parallel
    {
      std::vector<double> f(n), out(n), z(n + 1);
      std::vector<int> v(n);
#pragma omp for
      for (int jb = 0; jb < nb; ++jb)
        for (int ja = 0; ja < na; ++ja) {
          const std::size_t base = ja * strides[a] + jb * strides[b];
          for (int q = 0; q < n; ++q) f[q] = d[base + q * strides[axis]];
          distance1d(f.data(), out.data(), n, v.data(), z.data());
          for (int q = 0; q < n; ++q) d[base + q * strides[axis]] = out[q];
        }
    }
  }
  return d;
}

}  // namespace

VoxelGrid voxelise(const std::function<bool(const Eigen::Vector3d&)>& contains, const Eigen::Vector3d& lower,
                   const Eigen::Vector3d& upper, double voxelSize, int margin) {
  VoxelGrid g = emptyGrid(lower, upper, voxelSize, margin);
#pragma omp parallel for
  for (int k = 0; k < g.count.z(); ++k)
    for (int j = 0; j < g.count.y(); ++j)
      for (int i = 0; i < g.count.x(); ++i) g.inside[g.index(i, j, k)] = contains(g.centre(i, j, k)) ? 1 : 0;
  return g;
}

VoxelGrid voxeliseSeed(const SeedShapeDef& def, int voxelsAlongLength, int margin) {
  validate(def);
  if (voxelsAlongLength < 8) throw std::invalid_argument("voxeliseSeed: need at least 8 voxels along the length");
  const Eigen::Vector3d half(def.length / 2, def.width / 2, def.thickness / 2);
  return voxelise([&def](const Eigen::Vector3d& p) { return seedContains(def, p); }, -half, half,
                  def.length / voxelsAlongLength, margin);
}

VoxelGrid voxeliseMesh(const TriangleMesh& mesh, int voxelsAlongLongestSide, int margin) {
  requireClosed(mesh, "voxeliseMesh");
  if (voxelsAlongLongestSide < 8)
    throw std::invalid_argument("voxeliseMesh: need at least 8 voxels along the longest side");
  Eigen::Vector3d lower, upper;
  meshBounds(mesh, lower, upper);
  VoxelGrid g = emptyGrid(lower, upper, (upper - lower).maxCoeff() / voxelsAlongLongestSide, margin);
  const double h = g.voxelSize;
  // Rays through voxel-centre rows are nudged off the lattice by an irrational fraction of a
  // voxel, so that they do not pass exactly through the vertices or edges of axis-aligned meshes.
  const double dy = h * 1.2345678e-4 * std::sqrt(2.0), dz = h * 0.8765432e-4 * std::sqrt(3.0);
  // Triangles binned by the rows k their z-extent spans.
  std::vector<std::vector<int>> byRow(g.count.z());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    double zmin = mesh.vertices[t[0]].z(), zmax = zmin;
    for (int v : t) {
      zmin = std::min(zmin, mesh.vertices[v].z());
      zmax = std::max(zmax, mesh.vertices[v].z());
    }
    const int k0 = std::max(0, static_cast<int>(std::floor((zmin - dz - g.origin.z()) / h)));
    const int k1 = std::min(g.count.z() - 1, static_cast<int>(std::ceil((zmax - dz - g.origin.z()) / h)));
    for (int k = k0; k <= k1; ++k) byRow[k].push_back(static_cast<int>(f));
  }
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < g.count.z(); ++k) {
    std::vector<double> crossings;
    for (int j = 0; j < g.count.y(); ++j) {
      const double y = g.origin.y() + j * h + dy, z = g.origin.z() + k * h + dz;
      crossings.clear();
      for (int f : byRow[k]) {
        const auto& t = mesh.triangles[f];
        const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        // Barycentric coordinates of (y, z) in the triangle projected on the y–z plane.
        const double det = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
        if (det == 0) continue;  // edge-on to the ray
        const double u = ((y - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (z - a.z())) / det;
        const double v = ((b.y() - a.y()) * (z - a.z()) - (y - a.y()) * (b.z() - a.z())) / det;
        if (u < 0 || v < 0 || u + v > 1) continue;
        crossings.push_back(a.x() + u * (b.x() - a.x()) + v * (c.x() - a.x()));
      }
      std::sort(crossings.begin(), crossings.end());
      std::size_t passed = 0;
      for (int i = 0; i < g.count.x(); ++i) {
        const double x = g.origin.x() + i * h;
        while (passed < crossings.size() && crossings[passed] < x) ++passed;
        g.inside[g.index(i, j, k)] = passed % 2 == 1 ? 1 : 0;
      }
    }
  }
  return g;
}

std::vector<double> distanceToOppositeKind(const VoxelGrid& grid) {
  const auto toOutside = squaredDistanceTo(grid, 0), toInside = squaredDistanceTo(grid, 1);
  std::vector<double> d(grid.inside.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = grid.voxelSize * std::sqrt(grid.inside[i] ? toOutside[i] : toInside[i]);
  return d;
}

std::vector<double> signedDistance(const VoxelGrid& grid) {
  auto d = distanceToOppositeKind(grid);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double s = d[i] - 0.5 * grid.voxelSize;
    d[i] = grid.inside[i] ? -s : s;
  }
  return d;
}

}  // namespace repose::dem
