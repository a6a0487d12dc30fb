#pragma once

#include <Eigen/Core>

#include "repose/dem/clump_shape.h"

namespace repose::dem {

/// Rigid-body properties of the union of a clump's spheres.
struct MassProperties {
  double volume = 0;                                       ///< Volume of the union [m³].
  double mass = 0;                                         ///< Mass [kg].
  Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero();  ///< In the shape's frame [m].
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< Inertia tensor about the centre of mass, shape frame [kg m²].
  Eigen::Vector3d principalMoments = Eigen::Vector3d::Zero();  ///< Ascending principal moments [kg m²].
  Eigen::Matrix3d principalAxes =
      Eigen::Matrix3d::Identity();  ///< Columns: principal axes (right-handed) in the shape frame.
};

/// Mass properties of the union of the spheres of `shape` with uniform `density` [kg/m³].
/// Integrated numerically: rays along x on a `resolution` × `resolution` grid in (y, z) over the
/// bounding box, each ray's chord through the union computed exactly (interval union), so only the
/// (y, z) directions are sampled (midpoint rule, error O(h²)). Throws std::invalid_argument on an
/// empty shape, a non-positive radius or density, or resolution < 8.
MassProperties computeMassProperties(const ClumpShape& shape, double density, int resolution = 400);

/// The mass properties of a shape enlarged by `factor` (scaledClumpShape), same density, from
/// those of the shape itself: volume and mass times factor³, centre of mass times factor, inertia
/// and principal moments times factor⁵, the same principal axes. computeMassProperties of the
/// enlarged shape samples it on a grid enlarged alike, so the two agree to rounding.
MassProperties scaledMassProperties(const MassProperties& properties, double factor);

}  // namespace repose::dem
