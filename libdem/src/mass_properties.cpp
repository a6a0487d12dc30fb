#include "repose/dem/mass_properties.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

namespace repose::dem {

namespace {

// Chord [a, b] of every sphere the line (y, z) crosses, merged into disjoint intervals, and the
// exact integrals ∫1, ∫x, ∫x² along the line over them.
struct RayMoments {
  double m0 = 0, m1 = 0, m2 = 0;
};

RayMoments rayMoments(const ClumpShape& s, double y, double z, std::vector<std::pair<double, double>>& chords) {
  chords.clear();
  for (std::size_t k = 0; k < s.radii.size(); ++k) {
    const Eigen::Vector3d& c = s.centres[k];
    const double h2 = s.radii[k] * s.radii[k] - (y - c.y()) * (y - c.y()) - (z - c.z()) * (z - c.z());
    if (h2 <= 0) continue;
    const double h = std::sqrt(h2);
    chords.emplace_back(c.x() - h, c.x() + h);
  }
  std::sort(chords.begin(), chords.end());
  RayMoments r;
  auto add = [&r](double a, double b) {
    r.m0 += b - a;
    r.m1 += (b * b - a * a) / 2;
    r.m2 += (b * b * b - a * a * a) / 3;
  };
  std::size_t k = 0;
  while (k < chords.size()) {
    double a = chords[k].first, b = chords[k].second;
    for (++k; k < chords.size() && chords[k].first <= b; ++k) b = std::max(b, chords[k].second);
    add(a, b);
  }
  return r;
}

}  // namespace

MassProperties computeMassProperties(const ClumpShape& shape, double density, int resolution) {
  if (shape.radii.empty() || shape.radii.size() != shape.centres.size())
    throw std::invalid_argument("computeMassProperties: the shape needs as many radii as centres, at least one");
  if (!(density > 0))
    throw std::invalid_argument("computeMassProperties: density must be > 0, got " + std::to_string(density));
  if (resolution < 8) throw std::invalid_argument("computeMassProperties: resolution must be >= 8");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (std::size_t k = 0; k < shape.radii.size(); ++k) {
    if (!(shape.radii[k] > 0))
      throw std::invalid_argument("computeMassProperties: sphere " + std::to_string(k) + " has radius " +
                                  std::to_string(shape.radii[k]) + ", must be > 0");
    lo = lo.cwiseMin(shape.centres[k] - Eigen::Vector3d::Constant(shape.radii[k]));
    hi = hi.cwiseMax(shape.centres[k] + Eigen::Vector3d::Constant(shape.radii[k]));
  }
  const double hy = (hi.y() - lo.y()) / resolution, hz = (hi.z() - lo.z()) / resolution;
  // Raw moments: volume, first moments, second moments ∫ x_a x_b dV.
  double v = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  std::vector<std::pair<double, double>> chords;
  for (int iz = 0; iz < resolution; ++iz) {
    const double z = lo.z() + (iz + 0.5) * hz;
    for (int iy = 0; iy < resolution; ++iy) {
      const double y = lo.y() + (iy + 0.5) * hy;
      const RayMoments r = rayMoments(shape, y, z, chords);
      if (r.m0 == 0) continue;
      const double w = hy * hz;
      v += w * r.m0;
      first += w * Eigen::Vector3d(r.m1, y * r.m0, z * r.m0);
      second(0, 0) += w * r.m2;
      second(1, 1) += w * (y * y * r.m0 + hy * hy / 12 * r.m0);  // midpoint rule + cell variance
      second(2, 2) += w * (z * z * r.m0 + hz * hz / 12 * r.m0);
      second(0, 1) += w * y * r.m1;
      second(0, 2) += w * z * r.m1;
      second(1, 2) += w * y * z * r.m0;
    }
  }
  second(1, 0) = second(0, 1);
  second(2, 0) = second(0, 2);
  second(2, 1) = second(1, 2);
  MassProperties p;
  p.volume = v;
  p.mass = density * v;
  p.centreOfMass = first / v;
  // Second moment about the centre of mass, then I = tr(S) 1 − S.
  const Eigen::Matrix3d s = density * (second - v * p.centreOfMass * p.centreOfMass.transpose());
  p.inertia = s.trace() * Eigen::Matrix3d::Identity() - s;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(p.inertia);
  p.principalMoments = eig.eigenvalues();
  p.principalAxes = eig.eigenvectors();
  if (p.principalAxes.determinant() < 0) p.principalAxes.col(2) *= -1;
  return p;
}

MassProperties scaledMassProperties(const MassProperties& properties, double factor) {
  const double k3 = factor * factor * factor, k5 = k3 * factor * factor;
  MassProperties p = properties;
  p.volume *= k3;
  p.mass *= k3;
  p.centreOfMass *= factor;
  p.inertia *= k5;
  p.principalMoments *= k5;
  return p;
}

}  // namespace repose::dem
