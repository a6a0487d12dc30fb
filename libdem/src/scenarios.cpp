#include "repose/dem/scenarios.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace repose::dem {

ClumpShape seedLikeClump(int spheres, double radius) {
  if (spheres < 1 || !(radius > 0)) throw std::invalid_argument("seedLikeClump: need spheres >= 1 and radius > 0");
  ClumpShape s;
  if (spheres == 1) return {{Eigen::Vector3d::Zero()}, {radius}};
  const int rows = spheres % 2 == 0 ? 2 : 1, perRow = spheres / rows;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < perRow; ++k) {
      const double u = perRow > 1 ? (2.0 * k / (perRow - 1) - 1) : 0;  // −1 … 1 along the row
      s.centres.emplace_back(0.8 * radius * (k - 0.5 * (perRow - 1)), rows == 2 ? (r - 0.5) * radius : 0, 0);
      s.radii.push_back(radius * (1 - 0.2 * u * u));
    }
  return s;
}

World makeBoxBed(const BedDef& d) {
  if (d.bodies == 0 || d.spheresPerClump < 1 || !(d.radius > 0) || !(d.spacing >= 1))
    throw std::invalid_argument("makeBoxBed: need bodies > 0, spheresPerClump >= 1, radius > 0, spacing >= 1");
  World world(d.world);
  const MaterialId seed = world.addMaterial({8.4e6, 0.35, 461.5});
  const MaterialId steel = world.addMaterial({8.2e10, 0.28, 7850});
  world.setPairProperties(seed, seed, {0.41, 0.4, 0.05});
  world.setPairProperties(seed, steel, {0.49, 0.4, 0.05});
  const ClumpShape shape = seedLikeClump(d.spheresPerClump, d.radius);
  const ClumpTypeId type = world.addClumpType(shape, seed);
  // Lattice pitch per axis: the bounding sphere's diameter (random orientations) or the
  // bounding box (aligned clumps), both about the centre of mass.
  const Eigen::Vector3d com = world.clumpTypeMassProperties(type).centreOfMass;
  double extent = 0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (std::size_t k = 0; k < shape.radii.size(); ++k) {
    extent = std::max(extent, (shape.centres[k] - com).norm() + shape.radii[k]);
    lo = lo.cwiseMin(shape.centres[k] - com - Eigen::Vector3d::Constant(shape.radii[k]));
    hi = hi.cwiseMax(shape.centres[k] - com + Eigen::Vector3d::Constant(shape.radii[k]));
  }
  const Eigen::Vector3d pitch =
      d.spacing * (d.randomOrientation ? Eigen::Vector3d::Constant(2 * extent) : Eigen::Vector3d(hi - lo));
  const std::size_t nx =
      d.columns ? d.columns
                : std::max<std::size_t>(1, static_cast<std::size_t>(std::cbrt(static_cast<double>(d.bodies))));
  const std::size_t layers = (d.bodies + nx * nx - 1) / (nx * nx);
  const Eigen::Vector3d size(nx * pitch.x(), nx * pitch.y(), layers * pitch.z());
  world.addBox({Eigen::Vector3d::Zero(), Eigen::Vector3d(size.x(), size.y(), 2 * size.z() + pitch.z()), steel});
  std::mt19937_64 rng(d.seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const double jitter = std::min(d.jitter, 0.5 * (d.spacing - 1) + 1e-12) * pitch.minCoeff() / d.spacing;
  for (std::size_t b = 0; b < d.bodies; ++b) {
    const std::size_t ix = b % nx, iy = (b / nx) % nx, iz = b / (nx * nx);
    ClumpInit init;
    init.pose.position = Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5).cwiseProduct(pitch) +
                         jitter * Eigen::Vector3d(u(rng), u(rng), u(rng));
    Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
    init.pose.orientation = d.randomOrientation && q.norm() > 1e-6 ? q.normalized() : Eigen::Quaterniond::Identity();
    init.pose.position -= init.pose.orientation * com;  // the lattice site is the centre of mass
    init.velocity = d.initialSpeed * Eigen::Vector3d(u(rng), u(rng), u(rng));
    world.addClump(type, init);
  }
  return world;
}

}  // namespace repose::dem
