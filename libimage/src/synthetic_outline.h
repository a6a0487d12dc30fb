#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

// The shape of a synthetic heap (synthetic_heap.h): two straight flanks meeting above the apex
// axis, with an optional parabolic cap and toe per side.
namespace repose::image::detail {

struct HeapOutline {
  double apexX = 0;             ///< the apex axis [px]
  double flankApexY = 0;        ///< row where the straight flanks meet [px]
  double baseY = 0;             ///< base line [px, on a pixel edge]
  double height = 0;            ///< baseY − flankApexY [px], as the heap was sized
  double cotL = 1, cotR = 1;    ///< cotangents of the left and right flank angles
  double capPx = 0, toePx = 0;  ///< depth of the cap below flankApexY, height of the toe [px]

  /// The top of the drawn shape [px].
  double topY() const { return flankApexY + capPx / 2; }
  /// Distance from the axis to the outline of the side whose flank has cotangent `cot`, at row y
  /// [px]; negative where the row does not cross the heap (above the top or below the base).
  double halfWidth(double y, double cot) const;
  /// The same at a height h above the base line [px].
  double halfWidthAbove(double h, double cot) const;
  /// True for a point inside the shape.
  bool contains(cv::Point2d p) const;
  /// Points on one side's outline from the top down to the base, every quarter row.
  std::vector<cv::Point2d> side(bool left) const;
};

/// Adds the exact area coverage of the shape to `cover` (CV_32F): analytic in x, 16 sub-rows in y.
void drawOutlineCoverage(cv::Mat& cover, const HeapOutline& outline);

/// Anti-aliased filled ellipses as coverage in [0, 1] (CV_32F).
cv::Mat ellipseCoverage(cv::Size size, const std::vector<cv::RotatedRect>& shapes);

}  // namespace repose::image::detail
