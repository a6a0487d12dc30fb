// Neighbour search: uniform cell grid filled by counting sort, half Verlet list with a skin,
// contact history carried over rebuilds by the key (i, j). Every stage gives the same list for
// any thread count and any cut of the rows between the threads: rows are built independently and
// sorted by j.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "world_impl.h"

namespace repose::dem {

void World::Impl::buildList() {
  const std::size_t n = spheres.size();
  ++profile.listRebuilds;
  std::swap(pairs, oldPairs);
  skin = def.skinFraction * maxRadius;
  const CellGrid grid = listGrid();
  if (def.reorderEvery > 0 && (rebuildsSinceSort == 0 || rebuildsSinceSort >= def.reorderEvery)) {
    reorderBodies(grid.lo, grid.cell, grid.dims);
    rebuildsSinceSort = 0;
  }
  ++rebuildsSinceSort;
  binSpheres(grid);

  // One search pass: each thread collects the rows of a contiguous block of spheres (its share,
  // searchBlocks) into its own buffer (rows sorted by j), then, once the row offsets are known,
  // copies them into the list and carries the history over. The transpose and the per-sphere
  // tables after it run on the same blocks of rows. The list does not depend on the thread count.
  pairs.rowStart.assign(n + 1, 0);
  const int nt = parallel() ? threads() : 1;
  if (rowScratch.size() < static_cast<std::size_t>(nt)) rowScratch.resize(static_cast<std::size_t>(nt));
  if (columnScratch.size() < static_cast<std::size_t>(nt)) columnScratch.resize(static_cast<std::size_t>(nt));
  const std::size_t nb = bodies.size();
  const std::vector<std::size_t> rowBlocks = searchBlocks(static_cast<std::size_t>(nt));
#pragma omp parallel num_threads(nt)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
    // The runtime may give the region fewer threads than asked for: then equal blocks.
    const bool planned = team + 1 == rowBlocks.size();
    const std::size_t lo = planned ? rowBlocks[t] : n * t / team;
    const std::size_t hi = planned ? rowBlocks[t + 1] : n * (t + 1) / team;
    std::vector<std::uint32_t>& buffer = rowScratch[t].value;
    const auto searchBegin = std::chrono::steady_clock::now();
    const std::size_t used = searchRows(grid, lo, hi, buffer);  // the thread's rows: buffer[0, used)
    searchSeconds[t] =
        planned ? std::chrono::duration<double>(std::chrono::steady_clock::now() - searchBegin).count() : 0;
#pragma omp barrier
#pragma omp single
    sizeList();
    const std::uint32_t pairBegin = pairs.rowStart[lo], pairEnd = pairs.rowStart[hi];
    if (hi > lo)
      std::copy(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(used), pairs.j.begin() + pairBegin);
    carryHistory(lo, hi);
    // Transpose: for each sphere, the column slots of the pairs in which it is j, in pair order;
    // per body the lowest and highest row that writes one of them. Each thread counts the columns
    // of its rows; a sphere's slots for the rows of thread t then begin after those of the lower
    // threads, so every slot is where a serial pass in row order puts it.
    ColumnScratch& mine = columnScratch[t].value;
    mine.cursor.assign(n, 0);
    mine.firstRow.assign(nb, static_cast<std::uint32_t>(n));
    mine.lastRow.assign(nb, 0);
    for (std::uint32_t p = pairs.rowStart[lo]; p < pairs.rowStart[hi]; ++p) ++mine.cursor[pairs.j[p]];
    foldColumnRows(lo, hi, mine.firstRow, mine.lastRow);
#pragma omp barrier
#pragma omp single
    placeColumns(team);
    for (std::size_t i = lo; i < hi; ++i)
      for (std::uint32_t p = pairs.rowStart[i]; p < pairs.rowStart[i + 1]; ++p)
        pairs.pairCol[p] = mine.cursor[pairs.j[p]]++;
    std::fill(pairs.colResult.begin() + pairBegin, pairs.colResult.begin() + pairEnd, PairList::ColumnResult{});
    std::copy(spheres.x.begin() + static_cast<std::ptrdiff_t>(lo), spheres.x.begin() + static_cast<std::ptrdiff_t>(hi),
              spheres.xRef.begin() + static_cast<std::ptrdiff_t>(lo));
    for (std::size_t s = lo; s < hi; ++s) wallNear[s] = nearAWall(s);
    // The partition's estimate of each body's work, here on all threads: the rows' touching flags
    // are all set since the transpose's single.
    if (nt > 1) estimateBodyWork(nb * t / team, nb * (t + 1) / team, true);
  }
  followSearchRates(static_cast<std::size_t>(nt));
  listValid = true;
  noteWallPoints();
  partitionBodies(static_cast<std::size_t>(nt), nt > 1);
}

World::Impl::CellGrid World::Impl::listGrid() const {
  // Cell edge ≥ the largest cut-off 2 R_max + skin. A sparse cloud (a few escaping spheres)
  // coarsens the grid instead of allocating a huge one.
  const std::size_t n = spheres.size();
  CellGrid grid;
  grid.lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = -grid.lo;
  for (std::size_t s = 0; s < n; ++s) {
    grid.lo = grid.lo.cwiseMin(spheres.x[s]);
    hi = hi.cwiseMax(spheres.x[s]);
  }
  grid.cell = 2 * maxRadius + skin;
  if (n > 0) {
    for (;;) {
      long total = 1;
      for (int a = 0; a < 3; ++a) {
        grid.dims[a] = static_cast<long>((hi[a] - grid.lo[a]) / grid.cell) + 1;
        total *= grid.dims[a];
      }
      if (total <= static_cast<long>(8 * n + 64)) break;
      grid.cell *= 1.5;
    }
  }
  grid.invCell = 1 / grid.cell;
  return grid;
}

void World::Impl::binSpheres(const CellGrid& grid) {
  const std::size_t n = spheres.size();
  const long cells = grid.cells();
  sphereCell.resize(n);
  cellStart.assign(static_cast<std::size_t>(cells) + 1, 0);
  for (std::size_t s = 0; s < n; ++s) {
    const long c = grid.cellOf(spheres.x[s]);
    sphereCell[s] = static_cast<std::uint32_t>(c);
    ++cellStart[static_cast<std::size_t>(c) + 1];
  }
  for (long c = 0; c < cells; ++c) cellStart[c + 1] += cellStart[c];
  cellSphere.resize(n);
  std::vector<std::uint32_t>& fill = rowCount;  // reused as the per-cell insertion cursor
  fill.assign(cellStart.begin(), cellStart.end() - 1);
  for (std::size_t s = 0; s < n; ++s) cellSphere[fill[sphereCell[s]]++] = static_cast<std::uint32_t>(s);
}

std::size_t World::Impl::appendPartners(const CellGrid& grid, std::size_t i, std::vector<std::uint32_t>& row,
                                        std::size_t used) const {
  // The test of a candidate decides only whether the next write is kept, not whether it happens:
  // the three conditions are data the branch predictor cannot learn, and the branchy form of this
  // loop ran at about one instruction per cycle. The row only ever grows, so a candidate's slot is
  // not zeroed first.
  const std::array<long, 3>& dims = grid.dims;
  const Eigen::Vector3d& xi = spheres.x[i];
  const long cx = grid.coord(xi, 0), cy = grid.coord(xi, 1), cz = grid.coord(xi, 2);
  const std::uint32_t bi = spheres.body[i];
  const double ri = spheres.r[i] + skin;
  std::uint32_t ranges[9][2];
  std::size_t nRanges = 0, candidates = 0;
  for (long z = std::max(0L, cz - 1); z <= std::min(dims[2] - 1, cz + 1); ++z)
    for (long y = std::max(0L, cy - 1); y <= std::min(dims[1] - 1, cy + 1); ++y) {
      const long cellRow = (z * dims[1] + y) * dims[0];
      const std::uint32_t begin = cellStart[cellRow + std::max(0L, cx - 1)];
      const std::uint32_t end = cellStart[cellRow + std::min(dims[0] - 1, cx + 1) + 1];
      ranges[nRanges][0] = begin, ranges[nRanges][1] = end;
      ++nRanges;
      candidates += end - begin;
    }
  if (row.size() < used + candidates) row.resize(used + candidates);
  std::uint32_t* out = row.data() + used;
  std::size_t kept = 0;
  for (std::size_t r = 0; r < nRanges; ++r)
    for (std::uint32_t k = ranges[r][0]; k < ranges[r][1]; ++k) {
      const std::uint32_t j = cellSphere[k];
      const double cut = ri + spheres.r[j];
      const bool near = (spheres.x[j] - xi).squaredNorm() < cut * cut;
      const bool partner = (j > i) & (spheres.body[j] != bi) & near;  // `&`: no branch in the inner loop
      out[kept] = j;
      kept += partner;
    }
  return used + kept;
}

std::size_t World::Impl::searchRows(const CellGrid& grid, std::size_t lo, std::size_t hi,
                                    std::vector<std::uint32_t>& buffer) {
  std::size_t used = 0;
  for (std::size_t i = lo; i < hi; ++i) {
    const std::size_t begin = used;
    used = appendPartners(grid, i, buffer, used);
    std::sort(buffer.begin() + static_cast<std::ptrdiff_t>(begin), buffer.begin() + static_cast<std::ptrdiff_t>(used));
    pairs.rowStart[i + 1] = static_cast<std::uint32_t>(used - begin);
  }
  return used;
}

void World::Impl::sizeList() {
  const std::size_t n = spheres.size(), nb = bodies.size();
  for (std::size_t i = 0; i < n; ++i) pairs.rowStart[i + 1] += pairs.rowStart[i];
  const std::size_t total = pairs.rowStart[n];
  pairs.j.resize(total);
  pairs.history.resize(total);
  pairs.rollingSpring.resize(rollingSprings() ? total : 0);
  pairs.reduced.resize(total);
  pairs.touching.resize(total);
  pairs.pairCol.resize(total);
  pairs.colResult.resize(total);
  pairs.colStart.resize(n + 1);
  pairs.firstColumnRow.resize(nb);
  pairs.lastColumnRow.resize(nb);
  wallNear.resize(n);
  bodyWork.resize(nb);
  bodyLastPartner.resize(nb);
}

void World::Impl::carryHistory(std::size_t lo, std::size_t hi) {
  const std::size_t oldRows = oldPairs.rowStart.empty() ? 0 : oldPairs.rowStart.size() - 1;
  const bool rolling = rollingSprings();
  for (std::size_t i = lo; i < hi; ++i) {
    // Both rows sorted by j: a merge.
    std::uint32_t o = 0, oEnd = 0;
    if (i < oldRows) {
      o = oldPairs.rowStart[i];
      oEnd = oldPairs.rowStart[i + 1];
    }
    const double ri = spheres.r[i], mi = constantsOf(spheres.body[i]).mass;
    for (std::uint32_t p = pairs.rowStart[i]; p < pairs.rowStart[i + 1]; ++p) {
      const std::uint32_t j = pairs.j[p];
      const double rj = spheres.r[j], mj = constantsOf(spheres.body[j]).mass;
      pairs.reduced[p] = {ri * rj / (ri + rj), mi * mj / (mi + mj)};
      while (o < oEnd && oldPairs.j[o] < j) ++o;
      if (o < oEnd && oldPairs.j[o] == j && oldPairs.touching[o]) {
        pairs.history[p] = oldPairs.history[o];
        if (rolling) pairs.rollingSpring[p] = oldPairs.rollingSpring[o];
        pairs.touching[p] = 1;
      } else {
        pairs.history[p] = {};
        if (rolling) pairs.rollingSpring[p].setZero();
        pairs.touching[p] = 0;
      }
    }
  }
}

void World::Impl::placeColumns(std::size_t team) {
  const std::size_t n = spheres.size(), nb = bodies.size();
  pairs.colStart[0] = 0;
  for (std::size_t s = 0; s < n; ++s) {
    std::uint32_t next = pairs.colStart[s];
    for (std::size_t u = 0; u < team; ++u) {
      const std::uint32_t count = columnScratch[u].value.cursor[s];
      columnScratch[u].value.cursor[s] = next;
      next += count;
    }
    pairs.colStart[s + 1] = next;
  }
  for (std::size_t b = 0; b < nb; ++b) {
    std::uint32_t first = static_cast<std::uint32_t>(n), last = 0;
    for (std::size_t u = 0; u < team; ++u) {
      first = std::min(first, columnScratch[u].value.firstRow[b]);
      last = std::max(last, columnScratch[u].value.lastRow[b]);
    }
    pairs.firstColumnRow[b] = first;
    pairs.lastColumnRow[b] = last;
  }
}

std::vector<std::size_t> World::Impl::searchBlocks(std::size_t team) {
  const std::size_t n = spheres.size();
  if (searchShare.size() != team) searchShare.assign(team, 1.0 / static_cast<double>(team));
  if (searchSeconds.size() != team) searchSeconds.assign(team, {});
  std::vector<std::size_t> rowBlocks(team + 1, n);
  rowBlocks[0] = 0;
  double cumulative = 0;
  for (std::size_t t = 1; t < team; ++t) {
    cumulative += searchShare[t - 1];
    const auto cut = static_cast<std::size_t>(std::llround(cumulative * static_cast<double>(n)));
    rowBlocks[t] = std::clamp(cut, rowBlocks[t - 1], n);
  }
  return rowBlocks;
}

void World::Impl::followSearchRates(std::size_t team) {
  // No time for a thread without rows, or for a region not as planned: the shares stay.
  if (!followRates(searchShare, searchSeconds)) return;
  // A floor keeps a thread that the host stalled in one build from being left without rows.
  const double floor = 0.25 / static_cast<double>(team);
  double total = 0;
  for (double& share : searchShare) total += share = std::max(floor, share);
  for (double& share : searchShare) share /= total;
}

void World::Impl::findColumnRows() {
  const std::size_t n = spheres.size();
  pairs.firstColumnRow.assign(bodies.size(), static_cast<std::uint32_t>(n));
  pairs.lastColumnRow.assign(bodies.size(), 0);
  foldColumnRows(0, n, pairs.firstColumnRow, pairs.lastColumnRow);
}

void World::Impl::foldColumnRows(std::size_t lo, std::size_t hi, std::vector<std::uint32_t>& first,
                                 std::vector<std::uint32_t>& last) const {
  for (std::size_t i = lo; i < hi; ++i)
    for (std::uint32_t p = pairs.rowStart[i]; p < pairs.rowStart[i + 1]; ++p) {
      const std::uint32_t b = spheres.body[pairs.j[p]], row = static_cast<std::uint32_t>(i);
      first[b] = std::min(first[b], row);
      last[b] = std::max(last[b], row);
    }
}

bool World::Impl::wallsMovedOn() const {
  if (wallPointAtNear.size() != walls.size()) return true;
  const double limit = 0.25 * skin * skin;
  for (std::size_t k = 0; k < walls.size(); ++k)
    if ((walls[k].point - wallPointAtNear[k]).squaredNorm() > limit) return true;
  return false;
}

void World::Impl::findWallNear() {
  const std::size_t n = spheres.size();
  wallNear.resize(n);
  for (std::size_t s = 0; s < n; ++s) wallNear[s] = nearAWall(s);
  noteWallPoints();
}

void World::Impl::noteWallPoints() {
  wallPointAtNear.resize(walls.size());
  for (std::size_t k = 0; k < walls.size(); ++k) wallPointAtNear[k] = walls[k].point;
}

bool World::Impl::nearAWall(std::size_t s) const {
  // Until the next list build a sphere stays within half the skin of xRef, and until the next
  // call a wall within half the skin of where it is now: a sphere whose gap to every wall is
  // larger than the skin cannot touch one before then.
  const std::size_t nw = walls.size();
  const double margin = skin;
  const Eigen::Vector3d& x = spheres.xRef[s];
  const double r = spheres.r[s];
  bool near = false;
  for (std::size_t k = 0; k < nw && !near; ++k) {
    const Wall& wall = walls[k];
    near = wallTouching[s * wallStride + k] != 0;
    if (wall.kind == WallKind::plane) {
      near = near || (x - wall.point).dot(wall.normal) < r + margin;  // behind the plane too
    } else if (wall.kind == WallKind::orificePlate) {
      // Within reach of the plate's either face; over the hole, of its rim.
      const Eigen::Vector3d d = x - wall.point;
      const double h = d.dot(wall.normal), reach = r + margin;
      if (std::abs(h) < reach) {
        const double rho = (d - h * wall.normal).norm();
        near = near || rho >= wall.radius || (wall.radius - rho) * (wall.radius - rho) + h * h < reach * reach;
      }
    } else {
      // The inner face between the rims, as wallContacts tests it, widened by the margin.
      const double z = x.z() - wall.point.z();
      const double dx = x.x() - wall.point.x(), dy = x.y() - wall.point.y();
      const double rho = std::sqrt(dx * dx + dy * dy);  // std::hypot: a third of this function's time
      near = near || (z >= -margin && z <= wall.height + margin && rho < wall.radius + margin &&
                      rho > wall.radius - r - margin);
    }
  }
  return near;
}

}  // namespace repose::dem
