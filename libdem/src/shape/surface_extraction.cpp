#include "repose/dem/surface_extraction.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace repose::dem {

namespace {

// Corner c of a cell (bits: x = 1, y = 2, z = 4). The six tetrahedra of Kuhn's triangulation
// share the diagonal 0 → 7 and step one axis at a time; every cell uses the same split, so the
// triangulations of neighbouring cells agree on their common face and the surface is closed.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra{
    {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};

class SurfaceBuilder {
 public:
  SurfaceBuilder(const VoxelGrid& g, const std::vector<double>& phi) : grid_(g), phi_(phi) {}

  void cell(int i, int j, int k) {
    std::array<std::size_t, 8> corner;
    for (int c = 0; c < 8; ++c) corner[c] = grid_.index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
    for (const auto& tet : kTetrahedra) {
      std::array<std::size_t, 4> in, out;
      int nIn = 0, nOut = 0;
      for (int c : tet) (phi_[corner[c]] < 0 ? in[nIn++] : out[nOut++]) = corner[c];
      if (nIn == 0 || nOut == 0) continue;
      if (nIn == 1) {
        triangle(edge(in[0], out[0]), edge(in[0], out[1]), edge(in[0], out[2]), in, nIn, out, nOut);
      } else if (nIn == 3) {
        triangle(edge(in[0], out[0]), edge(in[1], out[0]), edge(in[2], out[0]), in, nIn, out, nOut);
      } else {
        const int a = edge(in[0], out[0]), b = edge(in[0], out[1]), c = edge(in[1], out[1]), d = edge(in[1], out[0]);
        triangle(a, b, c, in, nIn, out, nOut);
        triangle(a, c, d, in, nIn, out, nOut);
      }
    }
  }

  TriangleMesh take() { return std::move(mesh_); }

 private:
  Eigen::Vector3d position(std::size_t index) const {
    const std::size_t nx = grid_.count.x(), ny = grid_.count.y();
    return grid_.centre(static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
                        static_cast<int>(index / (nx * ny)));
  }

  // The surface vertex on the edge from an inside to an outside centre, shared by every
  // tetrahedron with that edge (linear interpolation of the signed distance to its zero).
  int edge(std::size_t inside, std::size_t outside) {
    const std::uint64_t key = static_cast<std::uint64_t>(inside) * grid_.inside.size() + outside;
    if (auto it = vertexOfEdge_.find(key); it != vertexOfEdge_.end()) return it->second;
    const double a = phi_[inside], b = phi_[outside];
    const double t = a / (a - b);
    mesh_.vertices.push_back(position(inside) + t * (position(outside) - position(inside)));
    const int id = static_cast<int>(mesh_.vertices.size()) - 1;
    vertexOfEdge_.emplace(key, id);
    return id;
  }

  // Adds a triangle, wound so that its normal points from the inside corners to the outside ones.
  void triangle(int a, int b, int c, const std::array<std::size_t, 4>& in, int nIn,
                const std::array<std::size_t, 4>& out, int nOut) {
    Eigen::Vector3d inC = Eigen::Vector3d::Zero(), outC = Eigen::Vector3d::Zero();
    for (int q = 0; q < nIn; ++q) inC += position(in[q]) / nIn;
    for (int q = 0; q < nOut; ++q) outC += position(out[q]) / nOut;
    const auto& v = mesh_.vertices;
    const Eigen::Vector3d n = (v[b] - v[a]).cross(v[c] - v[a]);
    if (n.dot(outC - inC) < 0) std::swap(b, c);
    mesh_.triangles.push_back({a, b, c});
  }

  const VoxelGrid& grid_;
  const std::vector<double>& phi_;
  TriangleMesh mesh_;
  std::unordered_map<std::uint64_t, int> vertexOfEdge_;
};

}  // namespace

TriangleMesh extractSurface(const VoxelGrid& grid) {
  const auto phi = signedDistance(grid);
  SurfaceBuilder builder(grid, phi);
  for (int k = 0; k + 1 < grid.count.z(); ++k)
    for (int j = 0; j + 1 < grid.count.y(); ++j)
      for (int i = 0; i + 1 < grid.count.x(); ++i) builder.cell(i, j, k);
  return builder.take();
}

}  // namespace repose::dem
