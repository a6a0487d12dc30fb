// Spatial re-sort of the bodies. A particle factory adds bodies in an order unrelated to space
// and a flow mixes them, so the partners in a list row and the bodies a gather reads lie all
// over memory; every few list rebuilds the bodies (and their spheres) are put back in the order
// of their cells (cell_order.h), so that neighbours in space are neighbours in memory. The public
// API keeps numbering bodies and spheres in the order they were added (bodyId / bodySlot,
// sphereId / sphereSlot). The order does not depend on the number of threads, so neither do the
// results; its moves of the state run side by side on the list build's threads.
#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <tuple>

#include "cell_order.h"
#include "world_impl.h"

namespace repose::dem {

namespace {

template <typename T>
void permute(std::vector<T>& v, const std::vector<std::uint32_t>& from, std::vector<T>& scratch) {
  scratch.resize(from.size());
  for (std::size_t k = 0; k < from.size(); ++k) scratch[k] = v[from[k]];
  v.swap(scratch);
}

template <typename T>
void permute(std::vector<T>& v, const std::vector<std::uint32_t>& from) {
  std::vector<T> scratch;
  permute(v, from, scratch);
}

}  // namespace

bool World::Impl::reorderBodies(const Eigen::Vector3d& lo, double cell, const std::array<long, 3>& dims) {
  const std::size_t nb = bodies.size(), ns = spheres.size();
  if (nb < 2) return false;
  const std::vector<std::uint32_t> bodyFrom = bodiesInCellOrder(lo, cell, dims);  // new slot → old slot
  bool identity = true;
  for (std::size_t k = 0; k < nb && identity; ++k) identity = bodyFrom[k] == k;
  if (identity) return false;
  std::vector<std::uint32_t> bodyTo(nb);  // old slot → new slot
  for (std::size_t k = 0; k < nb; ++k) bodyTo[bodyFrom[k]] = static_cast<std::uint32_t>(k);
  // Spheres follow their bodies, keeping their order within a body.
  std::vector<std::uint32_t> sphereFrom;
  sphereFrom.reserve(ns);
  for (std::uint32_t ob : bodyFrom)
    for (std::uint32_t s = 0; s < bodies.sphereCount[ob]; ++s) sphereFrom.push_back(bodies.firstSphere[ob] + s);
  std::vector<std::uint32_t> sphereTo(ns);
  for (std::size_t k = 0; k < ns; ++k) sphereTo[sphereFrom[k]] = static_cast<std::uint32_t>(k);
    // Three independent moves, on the list build's threads: each writes only its own state and
    // reads the others' through the maps passed to it.
#pragma omp parallel sections num_threads(parallel() ? threads() : 1)
  {
#pragma omp section
    moveBodiesAndSpheres(bodyFrom, bodyTo, sphereFrom);
#pragma omp section
    moveWallRows(sphereFrom);
#pragma omp section
    renumberOldList(sphereTo);
  }
  return true;
}

std::vector<std::uint32_t> World::Impl::bodiesInCellOrder(const Eigen::Vector3d& lo, double cell,
                                                          const std::array<long, 3>& dims) const {
  // By the key of the body's cell, ties by the current slot (stable). The key's grid halves the
  // list's cells, so that within a list cell, too, the order follows space and not the order the
  // bodies came in: a shuffled lattice then runs as fast as one added in order
  // (docs/PERFORMANCE.md, "Linear cost"). A clump's centre of mass may lie just outside its
  // spheres' grid: it takes the nearest cell.
  const std::size_t nb = bodies.size();
  constexpr long split = 2;
  std::array<long, 3> keyDims = dims;
  for (long& d : keyDims) d *= split;
  const CellOrder order = CellOrder::of(keyDims);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(nb);
  const double invCell = split / cell;
  for (std::size_t b = 0; b < nb; ++b) {
    const Eigen::Vector3d c = (bodies.x[b] - lo) * invCell;
    std::array<long, 3> at{};
    for (int a = 0; a < 3; ++a) at[a] = static_cast<long>(std::clamp(c[a], 0.0, static_cast<double>(keyDims[a] - 1)));
    keyed[b] = {order.key(at), static_cast<std::uint32_t>(b)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> bodyFrom(nb);
  for (std::size_t k = 0; k < nb; ++k) bodyFrom[k] = keyed[k].second;
  return bodyFrom;
}

void World::Impl::moveBodiesAndSpheres(const std::vector<std::uint32_t>& bodyFrom,
                                       const std::vector<std::uint32_t>& bodyTo,
                                       const std::vector<std::uint32_t>& sphereFrom) {
  const std::size_t nb = bodies.size(), ns = spheres.size();
  std::vector<Eigen::Vector3d> v3;
  for (auto* a : {&bodies.x, &bodies.v, &bodies.L, &bodies.w, &bodies.f, &bodies.t}) permute(*a, bodyFrom, v3);
  permute(bodies.q, bodyFrom);
  permute(bodies.spin, bodyFrom);
  permute(bodies.rot, bodyFrom);
  std::vector<std::uint32_t> u;
  for (auto* a : {&bodies.type, &bodies.sphereCount, &bodyId}) permute(*a, bodyFrom, u);
  for (std::uint32_t b = 0, first = 0; b < nb; ++b) {
    bodies.firstSphere[b] = first;
    first += bodies.sphereCount[b];
  }
  for (std::size_t k = 0; k < nb; ++k) bodySlot[bodyId[k]] = static_cast<std::uint32_t>(k);

  for (auto* a : {&spheres.x, &spheres.offset, &spheres.xRef}) permute(*a, sphereFrom, v3);
  std::vector<double> d;
  for (auto* a : {&spheres.r, &spheres.invR}) permute(*a, sphereFrom, d);
  for (auto* a : {&spheres.body, &sphereId}) permute(*a, sphereFrom, u);
  for (std::uint32_t& b : spheres.body) b = bodyTo[b];
  permute(spheres.material, sphereFrom);
  for (std::size_t k = 0; k < ns; ++k) sphereSlot[sphereId[k]] = static_cast<std::uint32_t>(k);
}

void World::Impl::moveWallRows(const std::vector<std::uint32_t>& sphereFrom) {
  if (wallStride == 0) return;
  // The sphere count from the map, not from `spheres`, which moveBodiesAndSpheres swaps meanwhile.
  const std::size_t ns = sphereFrom.size();
  std::vector<contact::History> h(wallHistory.size());
  std::vector<Eigen::Vector3d> rolling(wallRollingSpring.size());
  std::vector<std::uint8_t> t(wallTouching.size());
  for (std::size_t k = 0; k < ns; ++k)
    for (std::size_t w = 0; w < wallStride; ++w) {
      h[k * wallStride + w] = wallHistory[sphereFrom[k] * wallStride + w];
      if (!rolling.empty()) rolling[k * wallStride + w] = wallRollingSpring[sphereFrom[k] * wallStride + w];
      t[k * wallStride + w] = wallTouching[sphereFrom[k] * wallStride + w];
    }
  wallHistory.swap(h);
  wallRollingSpring.swap(rolling);
  wallTouching.swap(t);
}

void World::Impl::renumberOldList(const std::vector<std::uint32_t>& sphereTo) {
  // Only touching pairs have any history to carry over. A pair whose ends swap order (i' > j')
  // sees its relative displacement and rolling spring from the other side: both change sign.
  if (oldPairs.rowStart.empty()) return;
  const std::size_t ns = sphereTo.size();  // not spheres.size(): moveBodiesAndSpheres swaps them meanwhile
  const bool withRolling = rollingSprings();
  std::vector<std::tuple<std::uint32_t, std::uint32_t, contact::History, Eigen::Vector3d>> kept;
  const std::size_t rows = oldPairs.rowStart.size() - 1;
  for (std::size_t i = 0; i < rows; ++i)
    for (std::uint32_t p = oldPairs.rowStart[i]; p < oldPairs.rowStart[i + 1]; ++p) {
      if (!oldPairs.touching[p]) continue;
      std::uint32_t a = sphereTo[i], b = sphereTo[oldPairs.j[p]];
      contact::History h = oldPairs.history[p];
      Eigen::Vector3d rolling = withRolling ? oldPairs.rollingSpring[p] : Eigen::Vector3d::Zero();
      if (a > b) {
        std::swap(a, b);
        h.spring = -h.spring;
        rolling = -rolling;
      }
      kept.emplace_back(a, b, h, rolling);
    }
  std::sort(kept.begin(), kept.end(), [](const auto& x, const auto& y) {
    return std::tie(std::get<0>(x), std::get<1>(x)) < std::tie(std::get<0>(y), std::get<1>(y));
  });
  oldPairs.rowStart.assign(ns + 1, 0);
  oldPairs.j.resize(kept.size());
  oldPairs.history.resize(kept.size());
  oldPairs.rollingSpring.resize(withRolling ? kept.size() : 0);
  oldPairs.touching.assign(kept.size(), 1);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    ++oldPairs.rowStart[std::get<0>(kept[k]) + 1];
    oldPairs.j[k] = std::get<1>(kept[k]);
    oldPairs.history[k] = std::get<2>(kept[k]);
    if (withRolling) oldPairs.rollingSpring[k] = std::get<3>(kept[k]);
  }
  for (std::size_t i = 0; i < ns; ++i) oldPairs.rowStart[i + 1] += oldPairs.rowStart[i];
}

}  // namespace repose::dem
