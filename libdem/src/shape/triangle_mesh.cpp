#include "repose/dem/triangle_mesh.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace repose::dem {

int countOpenEdges(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  int open = 0;
  for (const auto& [edge, n] : uses)
    if (n != 2) ++open;
  return open;
}

void requireClosed(const TriangleMesh& mesh, const std::string& name) {
  if (mesh.triangles.empty()) throw std::invalid_argument(name + ": mesh has no triangles");
  const int nv = static_cast<int>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int v : mesh.triangles[f])
      if (v < 0 || v >= nv)
        throw std::invalid_argument(name + ": triangle " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(v) + " of " + std::to_string(nv));
  if (const int open = countOpenEdges(mesh); open > 0)
    throw std::invalid_argument(name + ": mesh is not closed (" + std::to_string(open) +
                                " edges not shared by exactly two triangles)");
}

double meshVolume(const TriangleMesh& mesh) {
  // Sum of signed tetrahedra (origin, a, b, c): V = Σ a · (b × c) / 6.
  double six = 0;
  for (const auto& t : mesh.triangles) six += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return std::abs(six) / 6;
}

void meshBounds(const TriangleMesh& mesh, Eigen::Vector3d& lower, Eigen::Vector3d& upper) {
  if (mesh.vertices.empty()) throw std::invalid_argument("meshBounds: mesh has no vertices");
  lower = upper = mesh.vertices.front();
  for (const auto& v : mesh.vertices) {
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
}

}  // namespace repose::dem
