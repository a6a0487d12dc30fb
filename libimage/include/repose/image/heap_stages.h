#pragma once

#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "repose/image/heap_profile.h"
#include "repose/image/line_fit.h"

// The stages of measureHeap, each usable (and tested) on its own. Masks are CV_8UC1, 255 = set.
// Results go to output arguments, OpenCV style, so that measureHeap can reuse its buffers from
// one photo to the next (fresh 12-MP buffers cost more in page faults than the work itself).
namespace repose::image {

/// An 8-bit single-channel image from 8-bit gray, BGR or BGRA (a gray input is shared, not
/// copied). Throws for other types or an empty image.
void toGray(const cv::Mat& image, cv::Mat& gray);

/// Splits gray into the bright (255) and the dark class (0) with the chosen method. Returns the
/// global threshold [gray level]: a pixel is bright when its level is above it; −1 for adaptive.
double binarise(const cv::Mat& gray, const MeasureOptions& options, cv::Mat& bright);

/// True when the heap is the dark class. Automatic: the background is whichever class holds most
/// of the top border row and the upper half of the left and right border columns (a heap standing
/// on the base reaches neither).
bool heapIsDark(const cv::Mat& bright, Polarity polarity);

/// The closing kernel used when none is given: 0.5 % of the shorter side, odd, at least 3 [px].
int defaultCloseKernelPx(cv::Size size);

/// Morphological closing with a square kernel, then every background region not connected to the
/// image border (a hole inside the heap) is filled. `filled` must not be `heapMask`.
void closeAndFillHoles(const cv::Mat& heapMask, int kernelPx, cv::Mat& filled);

/// The base line: the first image row below the heap.
struct BaseLine {
  int y = 0;
  /// A plate or floor edge was seen beside the heap (false: only the heap's own lower edge).
  bool plateFound = false;
};

/// Finds the base: the uppermost row-wide horizontal edge in the gray image below the top of the
/// largest region (a plate's top edge, or the heap's lower edge on a plain floor). A row is an
/// edge where the mean gray of the k rows below differs from the k rows above (k = 1 % of the
/// height, ≥ 4) by a fifth of the heap/background contrast in at least half as many columns as
/// at the strongest such row (and ≥ 5 % of the columns). plateFound: the step is also present
/// in most columns beside the heap. No edge at all: the row below the largest region.
BaseLine findBaseLine(const cv::Mat& filledMask, const cv::Mat& gray);

/// The heap: of the connected regions above baseY that reach down to the base, the largest.
/// Rows from baseY down are cleared. Throws std::runtime_error when there is none or it is less
/// than 10 px high.
void selectHeap(const cv::Mat& filledMask, int baseY, cv::Mat& heap);

/// Left and right silhouette boundary, one point per row from the top of the heap to baseY − 1.
/// With a global threshold (≥ 0) the crossing is refined to sub-pixel accuracy by interpolating
/// the gray level between the outermost heap pixel and its outer neighbour; else the pixel edge.
struct Boundaries {
  std::vector<cv::Point2d> left, right;
  int apexY = 0;
};
Boundaries extractBoundaries(const cv::Mat& heapMask, const cv::Mat& gray, double threshold, bool darkHeap);

/// The boundary points whose height above the base lies in [from, to] × (baseY − apexY).
std::vector<cv::Point2d> cropToFitWindow(const std::vector<cv::Point2d>& boundary, int baseY, int apexY, double from,
                                         double to);

/// The boundary points that are the heap's outline, not the image's edge: where a heap runs off
/// the picture, its outermost pixel in a row is the first or last column and the boundary point
/// lies on the border (x = −0.5 or width − 0.5).
std::vector<cv::Point2d> insideImage(const std::vector<cv::Point2d>& boundary, int imageWidth);

/// A straight line through one side's boundary points; its angle by eq. 16.
SideFit fitSide(std::span<const cv::Point2d> points, FitMethod method);

}  // namespace repose::image
