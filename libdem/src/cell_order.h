// The order of the spatial re-sort (spatial_order.cpp): the cells of a grid over the bodies (half
// the list's cells) in lexicographic order, its longest axis slowest and its shortest fastest, as
// LAMMPS sorts its atoms by bin.
//
// Why not a space-filling curve: the contact pass walks the bodies in memory order, and a row's
// partners lie in the sphere's own cell and the cells next to it. In this order those are at
// most one plane of the two faster axes away in memory, so the partner lines the pass reads and
// writes stay in a window of about two planes that moves with it: the smallest such window when
// the longest axis is the slowest. The Morton order that this replaced keeps most neighbours
// closer but puts some far away at every level of its curve, and at 32k spheres on one thread
// those came from beyond L2: docs/PERFORMANCE.md, "Linear cost".
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

namespace repose::dem {

struct CellOrder {
  std::array<int, 3> axis{0, 1, 2};              ///< slowest first
  std::array<std::uint64_t, 3> stride{1, 1, 1};  ///< key step per cell along axis[0], axis[1], axis[2]

  /// For a grid of dims[a] cells along axis a (each ≥ 1). Equal extents keep the axes' own order,
  /// so the order depends on the grid alone.
  static CellOrder of(const std::array<long, 3>& dims) {
    CellOrder o;
    std::stable_sort(o.axis.begin(), o.axis.end(), [&](int a, int b) { return dims[a] > dims[b]; });
    o.stride = {static_cast<std::uint64_t>(dims[o.axis[1]] * dims[o.axis[2]]),
                static_cast<std::uint64_t>(dims[o.axis[2]]), 1};
    return o;
  }
  /// The sort key of cell (c[0], c[1], c[2]), each within [0, dims[a]).
  std::uint64_t key(const std::array<long, 3>& c) const {
    return stride[0] * static_cast<std::uint64_t>(c[axis[0]]) + stride[1] * static_cast<std::uint64_t>(c[axis[1]]) +
           static_cast<std::uint64_t>(c[axis[2]]);
  }
};

}  // namespace repose::dem
