#pragma once

#include <cstddef>

#include "repose/dem/clump_shape.h"
#include "repose/dem/world.h"

// Ready-made worlds shared by the tests and the benchmarks.
namespace repose::dem {

/// A seed-like clump of `spheres` spheres: two rows (one if odd) along x, radii tapering from
/// `radius` in the middle to 0.8 × radius at the ends, centres 0.8 × radius apart along a row,
/// rows `radius` apart in y.
ClumpShape seedLikeClump(int spheres, double radius);

/// Clumps on a jittered cubic lattice in a closed box under gravity (seed-like material: G 8.4 MPa,
/// ν 0.35, ρ 461.5 kg/m³, e 0.41, μs 0.4, μr 0.05; steel walls).
struct BedDef {
  std::size_t bodies = 1000;      ///< Number of clumps, > 0.
  int spheresPerClump = 1;        ///< Spheres per clump (1: single spheres), ≥ 1.
  double radius = 3e-3;           ///< Largest sphere radius [m], > 0.
  double spacing = 1.2;           ///< Lattice pitch / clump bounding diameter, > 1 (1.0: touching).
  double jitter = 0.05;           ///< Random offset amplitude / clump bounding diameter.
  std::size_t columns = 0;        ///< Lattice columns per horizontal axis; 0: about the cube root of bodies.
  unsigned seed = 1;              ///< Random seed (jitter, orientations, initial velocities).
  double initialSpeed = 0.1;      ///< Random initial speed amplitude [m/s].
  bool randomOrientation = true;  ///< false: aligned clumps, lattice pitch from the clump bounding box per
                                  ///< axis (a dense bed of elongated clumps); true: pitch from the bounding sphere.
  WorldDef world;                 ///< Time step, threads, contact model.
};

/// Builds the bed; the box is the lattice's footprint, twice its height.
World makeBoxBed(const BedDef& def);

}  // namespace repose::dem
