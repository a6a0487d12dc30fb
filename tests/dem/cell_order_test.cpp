// The order of the spatial re-sort (cell_order.h): lexicographic, the grid's longest axis slowest,
// so that every cell's neighbours lie within one plane of the two faster axes in key order.
#include <algorithm>
#include <array>
#include <cstdint>
#include <set>

#include <doctest/doctest.h>

#include "cell_order.h"

using namespace repose;

namespace {

// The largest key distance between a cell and any of its 26 neighbours, over the whole grid.
std::uint64_t widestNeighbourGap(const dem::CellOrder& order, const std::array<long, 3>& dims) {
  std::uint64_t widest = 0;
  for (long x = 0; x < dims[0]; ++x)
    for (long y = 0; y < dims[1]; ++y)
      for (long z = 0; z < dims[2]; ++z) {
        const std::uint64_t k = order.key({x, y, z});
        for (long dx = -1; dx <= 1; ++dx)
          for (long dy = -1; dy <= 1; ++dy)
            for (long dz = -1; dz <= 1; ++dz) {
              const std::array<long, 3> n{x + dx, y + dy, z + dz};
              bool inside = true;
              for (int a = 0; a < 3; ++a) inside = inside && n[a] >= 0 && n[a] < dims[a];
              if (!inside) continue;
              const std::uint64_t kn = order.key(n);
              widest = std::max(widest, kn > k ? kn - k : k - kn);
            }
      }
  return widest;
}

}  // namespace

TEST_CASE("dem cell order: the longest axis is the slowest and the shortest the fastest") {
  const std::array<long, 3> dims{7, 40, 3};
  const dem::CellOrder order = dem::CellOrder::of(dims);
  CHECK(order.axis == std::array<int, 3>{1, 0, 2});
  CHECK(order.key({0, 0, 1}) == 1);      // along z, the fastest
  CHECK(order.key({1, 0, 0}) == 3);      // along x: one line of 3 cells
  CHECK(order.key({0, 1, 0}) == 7 * 3);  // along y: one plane of 7 × 3 cells
  CHECK(order.key({6, 39, 2}) == 7 * 40 * 3 - 1);
}

TEST_CASE("dem cell order: every cell of the grid has its own key, from 0 up") {
  const std::array<long, 3> dims{5, 4, 6};
  const dem::CellOrder order = dem::CellOrder::of(dims);
  std::set<std::uint64_t> keys;
  for (long x = 0; x < dims[0]; ++x)
    for (long y = 0; y < dims[1]; ++y)
      for (long z = 0; z < dims[2]; ++z) keys.insert(order.key({x, y, z}));
  CHECK(keys.size() == 5 * 4 * 6);
  CHECK(*keys.begin() == 0);
  CHECK(*keys.rbegin() == 5 * 4 * 6 - 1);
}

TEST_CASE("dem cell order: equal extents keep the axes' own order") {
  const dem::CellOrder order = dem::CellOrder::of({4, 9, 9});
  CHECK(order.axis == std::array<int, 3>{1, 2, 0});
}

TEST_CASE("dem cell order: neighbours lie within one plane of the faster axes, the smallest such window") {
  // The window the contact pass's partner lines stay in. Any other choice of the slowest axis
  // gives a wider one; a Morton order of the same grid has neighbours much farther apart.
  const std::array<long, 3> dims{12, 30, 5};
  const dem::CellOrder order = dem::CellOrder::of(dims);
  const std::uint64_t plane = 12 * 5;
  CHECK(widestNeighbourGap(order, dims) == plane + 5 + 1);
  dem::CellOrder xSlowest;
  xSlowest.axis = {0, 1, 2};
  xSlowest.stride = {30 * 5, 5, 1};
  CHECK(widestNeighbourGap(xSlowest, dims) > widestNeighbourGap(order, dims));
}
