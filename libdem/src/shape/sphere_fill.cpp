#include "repose/dem/sphere_fill.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>

namespace repose::dem {

namespace {

void validate(const SphereFillOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("fillSpheres: " + what); };
  if (o.sphereCount < 1 || o.sphereCount > 1000)
    fail("sphere count must be in 1 … 1000 (got " + std::to_string(o.sphereCount) + ")");
  if (!(o.outsideWeight >= 0)) fail("outside weight must be ≥ 0 (got " + std::to_string(o.outsideWeight) + ")");
  if (o.protrusionSteps < 0) fail("protrusion steps must be ≥ 0 (got " + std::to_string(o.protrusionSteps) + ")");
  if (!(o.minRadius >= 0)) fail("minimum radius must be ≥ 0 (got " + std::to_string(o.minRadius) + ")");
  if (o.maxCandidateCentres < 1) fail("max candidate centres must be ≥ 1");
  if (o.refinePasses < 0) fail("refine passes must be ≥ 0 (got " + std::to_string(o.refinePasses) + ")");
}

// A sphere on the grid: centre in voxel units (continuous) and radius in voxel units.
struct GridSphere {
  Eigen::Vector3d centre;
  double radius;
};

// The voxels of a sphere, visited in a fixed order: those whose centre lies within the radius.
template <class Visit>
void forEachVoxel(const VoxelGrid& g, const GridSphere& s, Visit&& visit) {
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, static_cast<int>(std::ceil(s.centre[a] - s.radius)));
    hi[a] = std::min(g.count[a] - 1, static_cast<int>(std::floor(s.centre[a] + s.radius)));
  }
  const double r2 = s.radius * s.radius;
  for (int k = lo[2]; k <= hi[2]; ++k) {
    const double dz = k - s.centre.z();
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const double dy = j - s.centre.y(), rest = r2 - dz * dz - dy * dy;
      if (rest < 0) continue;
      const double dx = std::sqrt(rest);
      const int i0 = std::max(lo[0], static_cast<int>(std::ceil(s.centre.x() - dx)));
      const int i1 = std::min(hi[0], static_cast<int>(std::floor(s.centre.x() + dx)));
      std::size_t idx = g.index(i0, j, k);
      for (int i = i0; i <= i1; ++i, ++idx) visit(idx);
    }
  }
}

// The union of the chosen spheres as per-voxel coverage counts, with the two error counts kept up
// to date: inside voxels no sphere covers (missed) and outside voxels some sphere covers (excess).
class Coverage {
 public:
  explicit Coverage(const VoxelGrid& g) : grid_(g), count_(g.inside.size(), 0), missed_(g.insideCount()) {}

  void add(const GridSphere& s) {
    forEachVoxel(grid_, s, [this](std::size_t i) {
      if (count_[i]++ > 0) return;
      if (grid_.inside[i])
        --missed_;
      else
        ++excess_;
    });
  }
  void remove(const GridSphere& s) {
    forEachVoxel(grid_, s, [this](std::size_t i) {
      if (--count_[i] > 0) return;
      if (grid_.inside[i])
        ++missed_;
      else
        --excess_;
    });
  }
  bool covered(std::size_t i) const { return count_[i] > 0; }
  double error(double outsideWeight) const { return static_cast<double>(missed_) + outsideWeight * excess_; }
  std::ptrdiff_t missed() const { return missed_; }
  std::ptrdiff_t excess() const { return excess_; }

 private:
  const VoxelGrid& grid_;
  std::vector<std::uint16_t> count_;
  std::ptrdiff_t missed_;
  std::ptrdiff_t excess_ = 0;
};

struct Candidate {
  int voxel;      // linear index of the centre voxel
  double radius;  // [voxels]
};

struct QueueEntry {
  double gain;
  int candidate;
  int stamp;  // the pick number at which `gain` was evaluated; -1: only an upper bound
  bool operator<(const QueueEntry& o) const {
    if (gain != o.gain) return gain < o.gain;
    return candidate > o.candidate;  // ties: the lower index first, for determinism
  }
};

Eigen::Vector3d voxelCoordinates(const VoxelGrid& g, std::size_t index) {
  const std::size_t nx = g.count.x(), ny = g.count.y();
  return Eigen::Vector3d(static_cast<double>(index % nx), static_cast<double>((index / nx) % ny),
                         static_cast<double>(index / (nx * ny)));
}

// Greedy pick, lazily evaluated (Minoux 1978): the gain of a candidate only falls as coverage
// grows (its penalty term is fixed), so a stale gain is an upper bound and the first entry that
// is fresh when popped is the true maximiser.
std::vector<GridSphere> greedyPick(const VoxelGrid& g, const SphereFillOptions& o, Coverage& coverage) {
  const double h = g.voxelSize;
  const auto distance = distanceToOppositeKind(g);
  int stride = 1;
  while (static_cast<double>(g.insideCount()) / (stride * stride * stride) > o.maxCandidateCentres) ++stride;
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < g.inside.size(); ++i) {
    if (!g.inside[i]) continue;
    if (stride > 1) {
      const Eigen::Vector3d c = voxelCoordinates(g, i);
      if (int(c.x()) % stride || int(c.y()) % stride || int(c.z()) % stride) continue;
    }
    const double inscribed = distance[i] / h - 0.5;  // the surface lies half-way between centres
    for (int step = 0; step <= o.protrusionSteps; ++step) {
      const double r = inscribed + 0.5 * step;
      if (r * h >= o.minRadius) candidates.push_back({static_cast<int>(i), r});
    }
  }
  if (candidates.empty())
    throw std::invalid_argument("fillSpheres: no candidate sphere (solid too thin for the minimum radius)");

  std::vector<std::uint8_t> usedCentre(g.inside.size(), 0);
  std::priority_queue<QueueEntry> queue;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const double r = candidates[c].radius;
    queue.push({4.0 / 3.0 * std::numbers::pi * (r + 1) * (r + 1) * (r + 1), static_cast<int>(c), -1});
  }
  std::vector<GridSphere> picked;
  while (static_cast<int>(picked.size()) < o.sphereCount && !queue.empty()) {
    const QueueEntry top = queue.top();
    queue.pop();
    const Candidate& cand = candidates[top.candidate];
    if (usedCentre[cand.voxel]) continue;  // one sphere per centre: concentric spheres are waste
    const GridSphere sphere{voxelCoordinates(g, cand.voxel), cand.radius};
    if (top.stamp == static_cast<int>(picked.size())) {
      coverage.add(sphere);
      picked.push_back(sphere);
      usedCentre[cand.voxel] = 1;
      continue;
    }
    double fresh = 0, outside = 0;
    forEachVoxel(g, sphere, [&](std::size_t i) {
      if (!g.inside[i])
        outside += 1;
      else if (!coverage.covered(i))
        fresh += 1;
    });
    queue.push({fresh - o.outsideWeight * outside, top.candidate, static_cast<int>(picked.size())});
  }
  return picked;
}

// Coordinate descent: each sphere in turn tries a radius change of ± h/2 and a centre shift of
// ± h/2 along each axis, keeping a move only when missed + w · excess falls.
void refine(const VoxelGrid& g, const SphereFillOptions& o, std::vector<GridSphere>& spheres, Coverage& coverage) {
  const double minRadius = std::max(0.5, o.minRadius / g.voxelSize);
  std::vector<GridSphere> moves;
  for (int pass = 0; pass < o.refinePasses; ++pass) {
    bool improved = false;
    for (auto& s : spheres) {
      moves.clear();
      moves.push_back({s.centre, s.radius + 0.5});
      if (s.radius - 0.5 >= minRadius) moves.push_back({s.centre, s.radius - 0.5});
      for (int a = 0; a < 3; ++a)
        for (double d : {-0.5, 0.5}) {
          GridSphere m = s;
          m.centre[a] += d;
          moves.push_back(m);
        }
      for (const auto& m : moves) {
        const double before = coverage.error(o.outsideWeight);
        coverage.remove(s);
        coverage.add(m);
        if (coverage.error(o.outsideWeight) < before - 0.5) {
          s = m;
          improved = true;
        } else {
          coverage.remove(m);
          coverage.add(s);
        }
      }
    }
    if (!improved) break;
  }
}

}  // namespace

SphereFillResult fillSpheres(const VoxelGrid& grid, const SphereFillOptions& options) {
  validate(options);
  if (grid.insideCount() == 0) throw std::invalid_argument("fillSpheres: the solid has no inside voxel");
  Coverage coverage(grid);
  auto spheres = greedyPick(grid, options, coverage);
  if (static_cast<int>(spheres.size()) < options.sphereCount)
    throw std::invalid_argument("fillSpheres: only " + std::to_string(spheres.size()) + " distinct spheres fit for " +
                                std::to_string(options.sphereCount) + " requested: use a finer grid");
  refine(grid, options, spheres, coverage);
  std::stable_sort(spheres.begin(), spheres.end(),
                   [](const GridSphere& a, const GridSphere& b) { return a.radius > b.radius; });
  SphereFillResult result;
  for (const auto& s : spheres) {
    result.shape.centres.push_back(grid.origin + grid.voxelSize * s.centre);
    result.shape.radii.push_back(grid.voxelSize * s.radius);
  }
  result.solidVoxels = grid.insideCount();
  result.missedVoxels = static_cast<std::size_t>(coverage.missed());
  result.excessVoxels = static_cast<std::size_t>(coverage.excess());
  return result;
}

ClumpMeasures measureClump(const ClumpShape& shape, double voxelSize) {
  if (shape.centres.empty() || shape.centres.size() != shape.radii.size())
    throw std::invalid_argument("measureClump: need as many radii as centres, at least one");
  if (!(voxelSize > 0)) throw std::invalid_argument("measureClump: voxel size must be > 0");
  ClumpMeasures m;
  m.lower = shape.centres[0] - Eigen::Vector3d::Constant(shape.radii[0]);
  m.upper = shape.centres[0] + Eigen::Vector3d::Constant(shape.radii[0]);
  m.minRadius = m.maxRadius = shape.radii[0];
  for (std::size_t i = 0; i < shape.radii.size(); ++i) {
    const double r = shape.radii[i];
    if (!(r > 0)) throw std::invalid_argument("measureClump: sphere " + std::to_string(i) + " has radius ≤ 0");
    m.lower = m.lower.cwiseMin(shape.centres[i] - Eigen::Vector3d::Constant(r));
    m.upper = m.upper.cwiseMax(shape.centres[i] + Eigen::Vector3d::Constant(r));
    m.minRadius = std::min(m.minRadius, r);
    m.maxRadius = std::max(m.maxRadius, r);
  }
  // A grid over the bounding box (mark-and-count, so overlaps are counted once).
  VoxelGrid g;
  g.voxelSize = voxelSize;
  for (int a = 0; a < 3; ++a) g.count[a] = static_cast<int>(std::ceil((m.upper[a] - m.lower[a]) / voxelSize)) + 1;
  g.origin = m.lower + 0.5 * voxelSize * Eigen::Vector3d::Ones();
  g.inside.assign(static_cast<std::size_t>(g.count.x()) * g.count.y() * g.count.z(), 0);
  for (std::size_t i = 0; i < shape.radii.size(); ++i) {
    const GridSphere s{(shape.centres[i] - g.origin) / voxelSize, shape.radii[i] / voxelSize};
    forEachVoxel(g, s, [&g](std::size_t idx) { g.inside[idx] = 1; });
  }
  m.unionVolume = g.insideVolume();
  return m;
}

}  // namespace repose::dem
