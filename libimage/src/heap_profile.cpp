#include "repose/image/heap_profile.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "repose/image/heap_overlay.h"
#include "repose/image/heap_stages.h"

namespace repose::image {

namespace {

void checkOptions(const MeasureOptions& o, cv::Size size) {
  if (!(o.fitFrom >= 0 && o.fitFrom < o.fitTo && o.fitTo <= 1))
    throw std::invalid_argument("fit window must satisfy 0 <= from < to <= 1, got " + std::to_string(o.fitFrom) +
                                " to " + std::to_string(o.fitTo));
  if (o.closeKernelPx < 0) throw std::invalid_argument("closing kernel must be >= 0 px");
  if (!(o.fixedThreshold >= 0 && o.fixedThreshold <= 255))
    throw std::invalid_argument("fixed threshold must be in [0, 255], got " + std::to_string(o.fixedThreshold));
  if (o.adaptiveBlockPx < 0 || (o.adaptiveBlockPx > 0 && (o.adaptiveBlockPx < 3 || o.adaptiveBlockPx % 2 == 0)))
    throw std::invalid_argument("adaptive block must be an odd number >= 3 px, got " +
                                std::to_string(o.adaptiveBlockPx));
  if (o.roi) {
    const cv::Rect whole(0, 0, size.width, size.height);
    if (o.roi->width < 16 || o.roi->height < 16 || (*o.roi & whole) != *o.roi)
      throw std::invalid_argument("region of interest " + std::to_string(o.roi->width) + "x" +
                                  std::to_string(o.roi->height) + "+" + std::to_string(o.roi->x) + "+" +
                                  std::to_string(o.roi->y) + " is not inside the " + std::to_string(size.width) + "x" +
                                  std::to_string(size.height) + " image (or smaller than 16x16)");
  }
}

std::string formatDeg(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// The boundary curves and the fit window drawn on the heap mask (the paper's Fig. 10f).
cv::Mat drawProfile(const cv::Mat& heap, const Boundaries& b, int fitTop, int fitBottom) {
  cv::Mat out;
  cv::cvtColor(heap / 3, out, cv::COLOR_GRAY2BGR);
  for (std::size_t i = 0; i < b.left.size(); ++i) {
    const int y = static_cast<int>(b.left[i].y);
    const bool inWindow = y >= fitTop && y <= fitBottom;
    const cv::Vec3b colour = inWindow ? cv::Vec3b(0, 255, 255) : cv::Vec3b(0, 128, 255);
    for (const auto& p : {b.left[i], b.right[i]}) {
      const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, out.cols - 1);
      out.at<cv::Vec3b>(y, x) = colour;
    }
  }
  return out;
}

struct Workspace {
  cv::Mat gray, mask, filled;
  bool grayIsInput = false;  // gray then shares the caller's pixels: never write into it
};

// The base line: the given row (in the region of interest's rows), else the one found.
BaseLine baseLine(const MeasureOptions& o, const cv::Rect& roi, const cv::Mat& filled, const cv::Mat& gray) {
  if (!o.baseY) return findBaseLine(filled, gray);
  BaseLine base;
  base.y = *o.baseY - roi.y;
  if (base.y <= 0 || base.y > gray.rows)
    throw std::invalid_argument("base line y=" + std::to_string(*o.baseY) + " is outside the image rows " +
                                std::to_string(roi.y + 1) + ".." + std::to_string(roi.y + gray.rows));
  return base;
}

// A line fit refuses points that all share one x: a side that is vertical in the window.
SideFit fitSlope(const std::vector<cv::Point2d>& points, FitMethod method, const char* side) {
  try {
    return fitSide(points, method);
  } catch (const std::invalid_argument&) {
    throw std::runtime_error(std::string("no heap found: the ") + side +
                             " side of the shape is vertical (a box, a wall or a column, not a heap's slope)");
  }
}

// Sides that disagree, or lines that fit their boundaries badly.
void addFitWarnings(HeapMeasurement& r) {
  if (std::abs(r.leftDeg - r.rightDeg) > 5)
    r.warnings.push_back("left and right angles differ by " + formatDeg(std::abs(r.leftDeg - r.rightDeg)) +
                         " deg (> 5 deg)");
  if (r.left.r2 < 0.95) r.warnings.push_back("left fit R^2 = " + formatDeg(r.left.r2) + " < 0.95");
  if (r.right.r2 < 0.95) r.warnings.push_back("right fit R^2 = " + formatDeg(r.right.r2) + " < 0.95");
}

// A heap cut off by the image border: rows of the fit window that end at it (`offLeft`,
// `offRight`, left out of the fit), or else a heap mask that touches it.
void addBorderWarning(HeapMeasurement& r, const cv::Mat& heap, std::size_t offLeft, std::size_t offRight) {
  const bool touchesLeft = cv::countNonZero(heap.col(0)) > 0;
  const bool touchesRight = cv::countNonZero(heap.col(heap.cols - 1)) > 0;
  if (offLeft > 0 || offRight > 0) {
    const auto rows = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " row" : " rows"); };
    r.warnings.push_back(std::string("the heap runs off the ") +
                         (offLeft && offRight
                              ? "left and right image borders: " + rows(offLeft) + " and " + rows(offRight)
                          : offLeft ? "left image border: " + rows(offLeft)
                                    : "right image border: " + rows(offRight)) +
                         " of the fit window end at the border and are left out of the fit; its foot and the base "
                         "line may not be in the picture");
  } else if (touchesLeft || touchesRight) {
    r.warnings.push_back(std::string("heap touches the ") +
                         (touchesLeft && touchesRight ? "left and right"
                          : touchesLeft               ? "left"
                                                      : "right") +
                         " image border: the profile may be cut off");
  }
}

// From the region of interest's coordinates to the whole image's.
void toImageCoordinates(HeapMeasurement& r, const cv::Rect& roi) {
  const double dx = roi.x, dy = roi.y;
  for (auto* side : {&r.left, &r.right}) side->intercept += dy - side->slope * dx;
  for (auto* curve : {&r.leftBoundary, &r.rightBoundary})
    for (auto& p : *curve) p += cv::Point2d(dx, dy);
  r.baseY += roi.y, r.apexY += roi.y, r.fitTopY += roi.y, r.fitBottomY += roi.y;
}

}  // namespace

HeapMeasurement measureHeap(const cv::Mat& image, const MeasureOptions& o) {
  if (image.empty()) throw std::runtime_error("empty image (no pixels)");
  checkOptions(o, image.size());
  const cv::Rect roi = o.roi.value_or(cv::Rect(0, 0, image.cols, image.rows));
  const cv::Mat input = image(roi);
  const auto emit = [&](const char* name, const cv::Mat& m) {
    if (o.onStage) o.onStage(name, m);
  };
  emit("a-input", input);

  // Buffers kept per thread from one call to the next (heap_stages.h says why).
  thread_local Workspace ws;
  if (ws.grayIsInput) ws.gray.release();
  toGray(input, ws.gray);
  ws.grayIsInput = input.channels() == 1;
  emit("b-gray", ws.gray);
  const double threshold = binarise(ws.gray, o, ws.mask);
  emit("c-binary", ws.mask);

  HeapMeasurement r;
  r.threshold = threshold;
  r.darkHeap = heapIsDark(ws.mask, o.polarity);
  // From here on the heap is white in the masks.
  if (r.darkHeap) cv::bitwise_not(ws.mask, ws.mask);
  emit("d-inverted", ws.mask);

  const int kernel = o.closeKernelPx > 0 ? o.closeKernelPx : defaultCloseKernelPx(ws.gray.size());
  closeAndFillHoles(ws.mask, kernel, ws.filled);
  emit("e-filled", ws.filled);

  const BaseLine base = baseLine(o, roi, ws.filled, ws.gray);
  selectHeap(ws.filled, base.y, ws.mask);
  const cv::Mat& heap = ws.mask;
  emit("f-heap", heap);

  const Boundaries bounds = extractBoundaries(heap, ws.gray, threshold, r.darkHeap);
  if (bounds.apexY == 0) throw std::runtime_error("no heap found: the region reaches the top of the image");
  r.baseY = base.y;
  r.apexY = bounds.apexY;
  r.plateFound = base.plateFound;
  r.heightPx = base.y - bounds.apexY;
  r.baseWidthPx = bounds.right.back().x - bounds.left.back().x;
  // Rows of the window: heights from·H … to·H above the base line at baseY − 0.5.
  r.fitBottomY = static_cast<int>(std::floor(base.y - 0.5 - o.fitFrom * r.heightPx));
  r.fitTopY = static_cast<int>(std::ceil(base.y - 0.5 - o.fitTo * r.heightPx));
  const auto leftWindow = cropToFitWindow(bounds.left, base.y, bounds.apexY, o.fitFrom, o.fitTo);
  const auto rightWindow = cropToFitWindow(bounds.right, base.y, bounds.apexY, o.fitFrom, o.fitTo);
  const auto leftPts = insideImage(leftWindow, heap.cols), rightPts = insideImage(rightWindow, heap.cols);
  if (o.onStage) o.onStage("g-profile", drawProfile(heap, bounds, r.fitTopY, r.fitBottomY));
  r.left = fitSlope(leftPts, o.fit, "left");
  r.right = fitSlope(rightPts, o.fit, "right");
  r.leftDeg = r.left.angleDeg;
  r.rightDeg = r.right.angleDeg;
  r.meanDeg = (r.leftDeg + r.rightDeg) / 2;  // the paper's ρ0: the mean of both sides
  r.meanSeDeg = 0.5 * std::hypot(r.left.angleSeDeg, r.right.angleSeDeg);
  r.leftBoundary = bounds.left;
  r.rightBoundary = bounds.right;

  addFitWarnings(r);
  addBorderWarning(r, heap, leftWindow.size() - leftPts.size(), rightWindow.size() - rightPts.size());
  if (!o.baseY && !base.plateFound)
    r.warnings.push_back("no plate found: the base line is the heap's lowest row (give --base-y to set it)");

  if (o.onStage) o.onStage("h-fit", drawMeasurementOverlay(input, r));
  if (roi.x != 0 || roi.y != 0) toImageCoordinates(r, roi);
  return r;
}

}  // namespace repose::image
