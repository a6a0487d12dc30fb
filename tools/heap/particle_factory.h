#pragma once

#include <gsl/gsl_rng.h>

#include <functional>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "heap_config.h"
#include "repose/dem/clump_shape.h"
#include "repose/dem/world.h"

// The heap test's particle factory (docs/HEAP.md "Fill"): seeds drawn from the volume
// distribution with random orientations, placed without overlap or rained from the top face.
namespace repose::cli {

/// One seed to be created: its template (scaled to its drawn volume) and orientation.
struct SeedDraw {
  dem::ClumpTypeId type = 0;
  double lengthFactor = 1;  ///< the shape is the factory's base enlarged by it
  dem::ClumpShape shape;
  Eigen::Quaterniond orientation;
};

/// Draws seeds one at a time; each gets its own clump type, scaled so that the union of its
/// spheres has the drawn volume (normal, redrawn beyond mean ± truncate·SD). The types' mass
/// properties are the base's scaled (dem::World::addScaledClumpTypes): one integral per call.
class SeedFactory {
 public:
  SeedFactory(const dem::ClumpShape& base, const HeapConfig& config);
  /// Draws a seed and adds its clump type to `world`.
  SeedDraw draw(dem::World& world, dem::MaterialId material, gsl_rng* rng) const;
  /// Draws `count` seeds, as `count` calls of draw would (the same shapes, orientations and
  /// types), with their clump types added together: the base integrated once for all of them.
  std::vector<SeedDraw> drawMany(dem::World& world, dem::MaterialId material, gsl_rng* rng, std::size_t count) const;
  /// The extreme sphere radii any draw can have [m] (at the truncation).
  double smallestRadius() const { return minRadius_ * scale(-config_.volumeTruncateSd); }
  /// The smallest sphere of the largest seed a draw can give [m]: no population's smallest
  /// sphere is larger.
  double smallestRadiusOfLargestSeed() const { return minRadius_ * scale(config_.volumeTruncateSd); }
  double largestRadius() const { return maxRadius_ * scale(config_.volumeTruncateSd); }
  double largestBoundingRadius() const;  ///< [m]

 private:
  double scale(double z) const;              // length factor of a seed z SDs from the mean volume
  SeedDraw drawUntyped(gsl_rng* rng) const;  // shape and orientation; no clump type yet

  const dem::ClumpShape& base_;
  const HeapConfig& config_;
  double baseVolume_ = 0, minRadius_ = 0, maxRadius_ = 0;
};

double boundingRadius(const dem::ClumpShape& s);

/// Random sequential placement without overlap inside the cylinder, bottom up: each seed tries
/// random positions in a thin band above the current floor; the floor rises when the band is full.
class SeedPlacer {
 public:
  /// `maxRadius`: no sphere placed or present is larger [m].
  SeedPlacer(const HeapConfig& config, double maxRadius);
  /// Adds the world's spheres as obstacles and starts the band at `floor` [m].
  void startAbove(const dem::World& world, double floor);
  /// Places the seed with every sphere below `ceiling` [m]; false (nothing added) once the band
  /// has reached the ceiling.
  bool place(dem::World& world, const SeedDraw& seed, gsl_rng* rng,
             double ceiling = std::numeric_limits<double>::infinity());
  double top() const { return top_; }  ///< highest sphere top placed so far [m]

 private:
  bool overlaps(const Eigen::Vector3d& p, double r) const;
  void add(const Eigen::Vector3d& p, double r);
  long long key(const Eigen::Vector3d& p, int dx = 0, int dy = 0, int dz = 0) const;

  double radius_, cell_, floor_ = 0, top_ = 0;
  std::unordered_map<long long, std::vector<std::pair<Eigen::Vector3d, double>>> cells_;
};

/// The paper's particle factory: seeds appear one at a time at rest just under the top face
/// (`wallHeight`), at random positions that overlap no sphere, `rain_rate_per_s` per second, and
/// fall. `next` gives the next seed (false when there are no more); `step(dt)` advances the
/// simulation and returns true to stop (interrupted); `enough()` is asked after every interval
/// and ends the rain when true.
void rainSeeds(dem::World& world, const std::function<bool(SeedDraw&)>& next, const HeapConfig& c, double wallHeight,
               gsl_rng* rng, const std::function<bool(double)>& step, const std::function<bool()>& enough);

/// The level of a bed of seeds in the cylinder [m]: the median, over square columns about four
/// sphere radii wide inside the cylinder, of the highest sphere top in each column (an empty column
/// counts 0). A single seed perched on top does not move it, unlike the highest top. `counts`
/// selects the spheres taken into account (all when empty).
double bedLevel(const dem::World& world, double cylinderRadius,
                const std::function<bool(std::size_t sphere)>& counts = {});

}  // namespace repose::cli
