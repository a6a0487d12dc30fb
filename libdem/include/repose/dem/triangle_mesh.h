#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace repose::dem {

/// A plain triangle surface mesh [m]: shared vertices and index triples. File formats are read
/// outside libdem (tools/mesh_loader.h); here the mesh is only geometry.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;      ///< vertex positions [m]
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices, one triple per face
};

/// Number of undirected edges not shared by exactly two triangles (0 for a closed mesh).
int countOpenEdges(const TriangleMesh& mesh);

/// Throws std::invalid_argument("<name>: ...") when the mesh has no triangles, an index out of
/// range, or open edges; `name` is what the message calls the mesh (usually its file).
void requireClosed(const TriangleMesh& mesh, const std::string& name);

/// Enclosed volume [m³] by the divergence theorem (absolute value: winding-independent).
double meshVolume(const TriangleMesh& mesh);

/// Axis-aligned bounds of the vertices [m].
void meshBounds(const TriangleMesh& mesh, Eigen::Vector3d& lower, Eigen::Vector3d& upper);

}  // namespace repose::dem
