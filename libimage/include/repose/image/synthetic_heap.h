#pragma once

#include <cstdint>

#include <opencv2/core/mat.hpp>

// Synthetic heap photos with exactly known side angles, for tests, benchmarks and the sample
// photos: two straight flanks standing on a base line, optionally with a rounded cap and a rounded
// toe, drawn with exact area coverage (analytic in x, 16 sub-rows in y), then optional seeds on the
// outline and inside the heap, plate band (plain or steel), holes, stray seeds, shadow, texture,
// lighting gradient, blur, noise and a JPEG round trip.
namespace repose::image {

struct SyntheticHeapOptions {
  /// Image width and height [px], ≥ 64 × 48.
  int width = 1280, height = 960;
  /// Left and right side angles [deg], in (0, 80).
  double leftDeg = 30, rightDeg = 30;
  /// Base line row as a fraction of the image height, in (0.3, 1].
  double baseFraction = 0.8;
  /// Height of the flanks' meeting point above the base as a fraction of the image height; 0 =
  /// the largest that keeps the base (toe included) within baseWidthFraction of the width and
  /// the apex below 15 % of the height. A given height may make the feet leave the image (the
  /// heap is then cut off at the borders).
  double heightFraction = 0;
  /// Largest share of the image width the (centred) base may take, in (0, 1].
  double baseWidthFraction = 0.75;
  /// Rounded cap: the top capFraction of the flanks' height is a parabola per side, tangent to
  /// its flank and level at the apex; the drawn top is capFraction / 2 of the height below the
  /// point where the flanks meet. In [0, 0.6].
  double capFraction = 0;
  /// Rounded toe: below toeFraction of the flanks' height each flank bends into the base along a
  /// parabola tangent to the flank and to the base (running out twice as far as the flank would).
  /// In [0, 0.3], and capFraction + toeFraction < 0.9 (some straight flank is left).
  double toeFraction = 0;
  /// Dark heap on a light background (true) or light on dark.
  bool darkHeap = true;
  /// Gray levels [0, 255] of heap and background for a dark heap; a light heap uses 255 − each.
  double heapLevel = 55, backgroundLevel = 205;
  /// Seed length [px] for the seeds on the outline, holes and stray seeds; 0 = 2.4 % of the
  /// shorter image side (at least 6 px). Seeds are half as wide as long.
  double seedLengthPx = 0;
  /// Seeds on the outline and inside the heap: the silhouette becomes the heap shape plus the
  /// seeds lying on it (a rough, seed-sized boundary whose mean runs parallel to each flank), and
  /// the heap is filled with seeds of varying gray, each with a lighter stripe (sunflower seeds).
  bool seedOutline = false;
  /// Draw a plate band below the base line with this gray level (255 − it for a light heap);
  /// < 0 = no plate (the floor looks like the background).
  double plateLevel = -1;
  /// Brushed steel: horizontal streaks of this amplitude [gray levels] on the plate band and a
  /// bright rim along its top edge; 0 = a plain band.
  double plateStreaks = 0;
  /// Number of background-coloured holes inside the heap.
  int holes = 0;
  /// Number of seed-sized blobs on the base beside the heap (not touching it).
  int straySeeds = 0;
  /// Soft shadow on the background: the heap's silhouette shifted to the right by this much [px],
  /// blurred by half of it and darkening the background by shadowStrength; 0 = none.
  double shadowOffsetPx = 0;
  /// Darkening in the shadow's core, in [0, 1).
  double shadowStrength = 0.3;
  /// Amplitude [gray levels] of a speckled texture on the background (and plate).
  double textureAmplitude = 0;
  /// Grain of that texture [px], ≥ 1: the spacing of its random values (linearly interpolated).
  double textureGrainPx = 6;
  /// Relative brightness change across the image (left→right and top→bottom), e.g. 0.3.
  double lightingGradient = 0;
  /// Gaussian blur sigma [px]; 0 = none.
  double blurSigmaPx = 0;
  /// Gaussian noise sigma [gray levels]; 0 = none.
  double noiseSigma = 0;
  /// JPEG-compress and decode the picture at this quality [1, 100]; 0 = none.
  int jpegQuality = 0;
  /// Random seed for holes, seeds, texture, shadow and noise.
  std::uint32_t seed = 1;
};

/// The drawn image and its ground truth.
struct SyntheticHeap {
  /// 8-bit BGR image.
  cv::Mat image;
  /// Base line y [px, pixel centres at integers; the heap covers y < baseY].
  double baseY = 0;
  /// Apex: the top of the drawn heap shape [px] (seeds on the outline may reach a little higher).
  double apexX = 0, apexY = 0;
  /// Row where the two straight flanks meet [px]: the apex of a heap without a cap.
  double flankApexY = 0;
  /// Rows [px] between which both sides are exactly their straight flanks (below the cap and
  /// above the toe): the part of the outline whose angle is the truth.
  double straightTopY = 0, straightBottomY = 0;
  /// Exact side angles [deg] of the straight flanks (the options' values).
  double leftDeg = 0, rightDeg = 0;
};

/// Draws a heap. Throws std::invalid_argument for options out of range or a heap that cannot fit.
SyntheticHeap drawSyntheticHeap(const SyntheticHeapOptions& options);

}  // namespace repose::image
