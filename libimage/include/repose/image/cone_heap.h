#pragma once

#include <vector>

#include "repose/image/render.h"

// Spheres whose envelope is an exact cone of known base angle: the ground truth for the
// renderer and the measurement of rendered heaps (tests, benchmarks, docs/RENDER.md).
namespace repose::image {

/// A heap of two half-cones sharing a vertical axis at x = y = 0 and an apex at `heightM`:
/// the half x < 0 has base angle leftAngleDeg, the half x ≥ 0 rightAngleDeg (equal angles give
/// a cone). Seen at azimuth 0 the image's left side is the x < 0 half.
struct ConeHeap {
  double leftAngleDeg = 30;      ///< base angle of the x < 0 half [deg], in (0, 90)
  double rightAngleDeg = 30;     ///< base angle of the x ≥ 0 half [deg], in (0, 90)
  double heightM = 0.04;         ///< apex height of the envelope above z = 0 [m], > 0
  double sphereRadiusM = 0.001;  ///< radius of every sphere [m], > 0
  /// Centre spacing on the surface [m], > 0; the envelope's scallops between neighbours are about
  /// spacing² / (8 · radius) deep.
  double spacingM = 0.0005;
  bool filled = false;  ///< also fill the inside with a cubic lattice of spacing 2·radius
};

/// The spheres: a shell of spheres tangent to the cone from inside (centres on the cone offset
/// inward by one radius, i.e. lowered by r / cos θ), every centre at z ≥ r so the heap rests on
/// z = 0. Between the rounded foot and the rounded apex the silhouette is the cone's generatrix
/// z = height − |u| · tan θ to within the scallop depth. Throws std::invalid_argument for bad fields.
std::vector<Sphere> coneHeapSpheres(const ConeHeap& heap);

}  // namespace repose::image
