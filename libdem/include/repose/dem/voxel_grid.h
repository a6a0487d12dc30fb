#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "repose/dem/seed_shape.h"
#include "repose/dem/triangle_mesh.h"

namespace repose::dem {

/// A solid sampled on a regular grid: voxel (i, j, k) has centre origin + h·(i, j, k) and is
/// inside when its centre is. The grid always has a margin of outside voxels around the solid.
struct VoxelGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< centre of voxel (0, 0, 0) [m]
  double voxelSize = 0;                              ///< edge h of a voxel [m], > 0
  Eigen::Vector3i count = Eigen::Vector3i::Zero();   ///< voxels along x, y, z
  std::vector<std::uint8_t> inside;                  ///< 1 = inside, x fastest

  std::size_t index(int i, int j, int k) const { return (static_cast<std::size_t>(k) * count.y() + j) * count.x() + i; }
  Eigen::Vector3d centre(int i, int j, int k) const { return origin + voxelSize * Eigen::Vector3d(i, j, k); }
  /// Number of inside voxels.
  std::size_t insideCount() const;
  /// Volume of the inside voxels [m³].
  double insideVolume() const;
};

/// Samples an inside test over the box [lower, upper] with voxel edge h [m] and `margin` extra
/// outside voxels on every side. Throws std::invalid_argument for h ≤ 0 or an empty box.
VoxelGrid voxelise(const std::function<bool(const Eigen::Vector3d&)>& contains, const Eigen::Vector3d& lower,
                   const Eigen::Vector3d& upper, double voxelSize, int margin);

/// The parametric seed on a grid with voxelsAlongLength voxels over its length.
VoxelGrid voxeliseSeed(const SeedShapeDef& def, int voxelsAlongLength, int margin = 4);

/// A closed mesh on a grid with voxelsAlongLongestSide voxels over its longest bounding-box side.
/// Inside by ray parity: a ray along +x through each row of voxel centres, crossings sorted.
VoxelGrid voxeliseMesh(const TriangleMesh& mesh, int voxelsAlongLongestSide, int margin = 4);

/// Euclidean distance [m] from every voxel centre to the nearest centre of the opposite kind
/// (inside voxels: to the nearest outside voxel; outside voxels: to the nearest inside voxel).
/// Exact, separable (Felzenszwalb & Huttenlocher 2012).
std::vector<double> distanceToOppositeKind(const VoxelGrid& grid);

/// Signed distance estimate [m] at every voxel centre, negative inside: the distance to the
/// opposite kind less half a voxel (the surface lies between the two centres).
std::vector<double> signedDistance(const VoxelGrid& grid);

}  // namespace repose::dem
