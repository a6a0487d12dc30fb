#include "particle_factory.h"

#include <gsl/gsl_randist.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "repose/dem/sphere_fill.h"

namespace repose::cli {

namespace {

constexpr int kPlacementTries = 400;

// Uniformly distributed rotation (Shoemake 1992, "Uniform random rotations").
Eigen::Quaterniond randomOrientation(gsl_rng* rng) {
  const double u1 = gsl_rng_uniform(rng), u2 = gsl_rng_uniform(rng), u3 = gsl_rng_uniform(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t2 = 2 * std::numbers::pi * u2, t3 = 2 * std::numbers::pi * u3;
  return Eigen::Quaterniond(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3)).normalized();
}

// Volume from the normal distribution, redrawn beyond mean ± truncate·SD.
double drawVolume(gsl_rng* rng, const HeapConfig& c) {
  for (;;) {
    const double z = gsl_ran_ugaussian(rng);
    if (std::abs(z) <= c.volumeTruncateSd) return (c.volumeMeanMm3 + z * c.volumeSdMm3) * 1e-9;
  }
}

}  // namespace

double boundingRadius(const dem::ClumpShape& s) {
  double b = 0;
  for (std::size_t i = 0; i < s.radii.size(); ++i) b = std::max(b, s.centres[i].norm() + s.radii[i]);
  return b;
}

SeedFactory::SeedFactory(const dem::ClumpShape& base, const HeapConfig& config) : base_(base), config_(config) {
  minRadius_ = *std::min_element(base.radii.begin(), base.radii.end());
  maxRadius_ = *std::max_element(base.radii.begin(), base.radii.end());
  baseVolume_ = dem::measureClump(base, minRadius_ / 6).unionVolume;
}

double SeedFactory::scale(double z) const {
  return std::cbrt((config_.volumeMeanMm3 + z * config_.volumeSdMm3) * 1e-9 / baseVolume_);
}

double SeedFactory::largestBoundingRadius() const {
  return boundingRadius(base_) * scale(config_.volumeTruncateSd);
}

SeedDraw SeedFactory::drawUntyped(gsl_rng* rng) const {
  // The generator's draws in this order: the seed's volume, then its orientation.
  SeedDraw seed;
  seed.lengthFactor = std::cbrt(drawVolume(rng, config_) / baseVolume_);
  seed.shape = dem::scaledClumpShape(base_, seed.lengthFactor);
  seed.orientation = randomOrientation(rng);
  return seed;
}

SeedDraw SeedFactory::draw(dem::World& world, dem::MaterialId material, gsl_rng* rng) const {
  SeedDraw seed = drawUntyped(rng);
  seed.type = world.addScaledClumpTypes(base_, {seed.lengthFactor}, material).front();
  return seed;
}

std::vector<SeedDraw> SeedFactory::drawMany(dem::World& world, dem::MaterialId material, gsl_rng* rng,
                                            std::size_t count) const {
  std::vector<SeedDraw> seeds;
  std::vector<double> factors;
  for (std::size_t i = 0; i < count; ++i) {
    seeds.push_back(drawUntyped(rng));
    factors.push_back(seeds.back().lengthFactor);
  }
  const std::vector<dem::ClumpTypeId> types = world.addScaledClumpTypes(base_, factors, material);
  for (std::size_t i = 0; i < count; ++i) seeds[i].type = types[i];
  return seeds;
}

SeedPlacer::SeedPlacer(const HeapConfig& config, double maxRadius)
    : radius_(0.5e-3 * config.cylinderDiameterMm), cell_(2 * maxRadius) {}

void SeedPlacer::startAbove(const dem::World& world, double floor) {
  cells_.clear();
  for (std::size_t i = 0; i < world.sphereCount(); ++i) add(world.spherePosition(i), world.sphereRadius(i));
  floor_ = floor;
}

bool SeedPlacer::place(dem::World& world, const SeedDraw& s, gsl_rng* rng, double ceiling) {
  const double rb = boundingRadius(s.shape);
  std::vector<Eigen::Vector3d> at(s.shape.radii.size());
  for (;;) {
    for (int t = 0; t < kPlacementTries; ++t) {
      const double rho = radius_ * std::sqrt(gsl_rng_uniform(rng)), phi = 2 * std::numbers::pi * gsl_rng_uniform(rng);
      const Eigen::Vector3d p(rho * std::cos(phi), rho * std::sin(phi), floor_ + rb * (1 + gsl_rng_uniform(rng)));
      bool ok = true;
      for (std::size_t i = 0; i < s.shape.radii.size() && ok; ++i) {
        const Eigen::Vector3d q = p + s.orientation * s.shape.centres[i];
        const double r = s.shape.radii[i];
        ok = q.z() - r > 0 && q.z() + r < ceiling && std::hypot(q.x(), q.y()) + r < radius_ && !overlaps(q, r);
        at[i] = q;
      }
      if (!ok) continue;
      for (std::size_t i = 0; i < s.shape.radii.size(); ++i) {
        add(at[i], s.shape.radii[i]);
        top_ = std::max(top_, at[i].z() + s.shape.radii[i]);
      }
      world.addClump(s.type, dem::Pose{p, s.orientation});
      return true;
    }
    floor_ += 0.25 * rb;
    if (floor_ + rb > ceiling) return false;
  }
}

bool SeedPlacer::overlaps(const Eigen::Vector3d& p, double r) const {
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(key(p, dx, dy, dz));
        if (it == cells_.end()) continue;
        for (const auto& [q, rq] : it->second)
          if ((q - p).squaredNorm() < (r + rq) * (r + rq)) return true;
      }
  return false;
}

void SeedPlacer::add(const Eigen::Vector3d& p, double r) {
  cells_[key(p)].emplace_back(p, r);
}

long long SeedPlacer::key(const Eigen::Vector3d& p, int dx, int dy, int dz) const {
  const auto x = static_cast<long long>(std::floor(p.x() / cell_)) + dx;
  const auto y = static_cast<long long>(std::floor(p.y() / cell_)) + dy;
  const auto z = static_cast<long long>(std::floor(p.z() / cell_)) + dz;
  return ((x & 0xfffff) << 40) | ((y & 0xfffff) << 20) | (z & 0xfffff);
}

void rainSeeds(dem::World& world, const std::function<bool(SeedDraw&)>& next, const HeapConfig& c, double wallHeight,
               gsl_rng* rng, const std::function<bool(double)>& step, const std::function<bool()>& enough) {
  const double R = 0.5e-3 * c.cylinderDiameterMm, interval = 1 / c.rainRatePerS;
  int waited = 0;
  std::size_t made = 0;
  SeedDraw s;
  for (bool more = next(s); more;) {
    const double rb = boundingRadius(s.shape);
    bool placed = false;
    for (int t = 0; t < kPlacementTries && !placed && R > rb; ++t) {
      const double rho = (R - rb) * std::sqrt(gsl_rng_uniform(rng)), phi = 2 * std::numbers::pi * gsl_rng_uniform(rng);
      const Eigen::Vector3d p(rho * std::cos(phi), rho * std::sin(phi), wallHeight - rb);
      bool free = true;
      for (std::size_t i = 0; i < world.sphereCount() && free; ++i) {
        const Eigen::Vector3d q = world.spherePosition(i);
        if (q.z() + world.sphereRadius(i) < p.z() - rb) continue;
        for (std::size_t k = 0; k < s.shape.radii.size() && free; ++k)
          free = (p + s.orientation * s.shape.centres[k] - q).norm() >= s.shape.radii[k] + world.sphereRadius(i);
      }
      if (!free) continue;
      world.addClump(s.type, dem::Pose{p, s.orientation});
      placed = true;
    }
    if (placed) {
      ++made;
      waited = 0;
      more = next(s);
    } else if (++waited > 2000) {
      throw std::runtime_error("the particle factory found no room for seed " + std::to_string(made + 1) +
                               " within 2000 intervals: the cylinder is full");
    }
    if (step(interval)) return;
    if (enough && enough()) return;
  }
}

double bedLevel(const dem::World& world, double cylinderRadius, const std::function<bool(std::size_t)>& counts) {
  double meanRadius = 0;
  for (std::size_t i = 0; i < world.sphereCount(); ++i) meanRadius += world.sphereRadius(i);
  if (world.sphereCount() == 0) return 0;
  meanRadius /= static_cast<double>(world.sphereCount());
  const double w = std::min(4 * meanRadius, cylinderRadius);
  const int n = static_cast<int>(std::ceil(cylinderRadius / w));
  // Columns on a square grid centred on the axis whose centre lies inside the cylinder.
  std::vector<double> tops(static_cast<std::size_t>((2 * n + 1) * (2 * n + 1)), 0.0);
  auto column = [&](double v) { return static_cast<int>(std::lround(v / w)) + n; };
  for (std::size_t i = 0; i < world.sphereCount(); ++i) {
    if (counts && !counts(i)) continue;
    const auto p = world.spherePosition(i);
    const int cx = column(p.x()), cy = column(p.y());
    if (cx < 0 || cy < 0 || cx > 2 * n || cy > 2 * n) continue;
    auto& t = tops[static_cast<std::size_t>(cy * (2 * n + 1) + cx)];
    t = std::max(t, p.z() + world.sphereRadius(i));
  }
  std::vector<double> inside;
  for (int cy = 0; cy <= 2 * n; ++cy)
    for (int cx = 0; cx <= 2 * n; ++cx)
      if (std::hypot((cx - n) * w, (cy - n) * w) <= cylinderRadius - 0.5 * w)
        inside.push_back(tops[static_cast<std::size_t>(cy * (2 * n + 1) + cx)]);
  if (inside.empty()) return 0;
  std::nth_element(inside.begin(), inside.begin() + static_cast<long>(inside.size() / 2), inside.end());
  return inside[inside.size() / 2];
}

}  // namespace repose::cli
