#pragma once

#include <random>

#include <opencv2/core/mat.hpp>

#include "synthetic_outline.h"

namespace repose::image::detail {

/// How the seeds of a synthetic heap look, on the dark-heap scale (synthetic_heap.h).
struct SeedLook {
  double lengthPx = 12;   ///< seed length; the width is half of it
  double heapLevel = 55;  ///< mean gray of a seed
  double contrast = 150;  ///< background minus heap gray: the stripes and the spread scale with it
};

/// Seeds lying on both sides of the outline, centred up to a quarter of their width inside it
/// and turned up to 40° from the outline's direction: their coverage is merged (maximum) into
/// `cover` above the base line. Every seed, and as many again filling the heap, is painted into
/// `level` with its own gray and a lighter stripe along its length.
void drawHeapSeeds(const HeapOutline& outline, const SeedLook& look, std::mt19937& rng, cv::Mat& cover, cv::Mat& level);

}  // namespace repose::image::detail
