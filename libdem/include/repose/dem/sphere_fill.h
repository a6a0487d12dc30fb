#pragma once

#include <Eigen/Core>

#include "repose/dem/clump_shape.h"
#include "repose/dem/voxel_grid.h"

namespace repose::dem {

/// How a voxelised solid is filled with spheres (docs/SHAPE.md, "Fill algorithm").
struct SphereFillOptions {
  int sphereCount = 50;        ///< spheres in the result, 1 … 1000 (the CLI allows 5 … 300).
  double outsideWeight = 1.0;  ///< cost of one covered outside voxel against one covered inside voxel, ≥ 0.
  int protrusionSteps = 2;     ///< candidate radii d, d + h/2, …, d + steps·h/2 (d: inscribed radius), ≥ 0.
  double minRadius = 0;        ///< no sphere smaller than this [m], ≥ 0.
  int refinePasses = 4;        ///< passes of radius/centre adjustment after the greedy pick, ≥ 0.
  /// Candidate centres are inside voxels on every s-th grid line, s the smallest stride that
  /// keeps their number at or below this (cost control for fine grids), ≥ 1.
  int maxCandidateCentres = 40000;
};

/// What a fill produced, measured on the fill's own grid.
struct SphereFillResult {
  ClumpShape shape;              ///< the spheres [m], largest first.
  std::size_t solidVoxels = 0;   ///< inside voxels of the solid.
  std::size_t missedVoxels = 0;  ///< inside voxels no sphere covers.
  std::size_t excessVoxels = 0;  ///< outside voxels some sphere covers.
};

/// Fills the solid of `grid` with exactly options.sphereCount spheres, deterministically:
/// greedy maximisation of (newly covered inside voxels − outsideWeight · outside voxels of the
/// sphere) over candidate spheres centred on inside voxels (lazy evaluation; the gain is
/// submodular, so lazy greedy picks what plain greedy would), then coordinate descent on each
/// sphere's radius and centre (± h/2) that lowers missed + outsideWeight · excess voxels.
/// Throws std::invalid_argument for bad options or a grid with no inside voxel.
SphereFillResult fillSpheres(const VoxelGrid& grid, const SphereFillOptions& options);

/// Geometry of a clump, measured independently of any fill grid.
struct ClumpMeasures {
  double unionVolume = 0;                           ///< volume of the union of the spheres [m³], by voxels of edge h
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();  ///< bounding box of the spheres [m]
  Eigen::Vector3d upper = Eigen::Vector3d::Zero();
  double minRadius = 0;  ///< smallest sphere radius [m]
  double maxRadius = 0;  ///< largest sphere radius [m]
};

/// Union volume on a grid of edge voxelSize [m] (> 0) and the exact bounding box.
/// Throws std::invalid_argument for an empty shape or mismatched centres/radii.
ClumpMeasures measureClump(const ClumpShape& shape, double voxelSize);

}  // namespace repose::dem
