#pragma once

#include <vector>

#include <Eigen/Core>

namespace repose::dem {

/// The geometry of a rigid multi-sphere particle in its own frame [m]: overlapping spheres,
/// centres and radii. It is what a seed-shape filler produces and what a clump template is
/// built from (mass properties follow from the union of the spheres and a density).
struct ClumpShape {
  std::vector<Eigen::Vector3d> centres;  ///< sphere centres in the shape's frame [m]
  std::vector<double> radii;             ///< sphere radii [m], > 0, one per centre
};

/// `shape` enlarged about its frame's origin by `factor`: every centre and radius times it.
ClumpShape scaledClumpShape(const ClumpShape& shape, double factor);

}  // namespace repose::dem
