#include <numbers>
#include <stdexcept>

#include "repose/image/heap_stages.h"

namespace repose::image {

Boundaries extractBoundaries(const cv::Mat& heapMask, const cv::Mat& gray, double threshold, bool darkHeap) {
  Boundaries b;
  b.apexY = -1;
  const bool refine = threshold >= 0;
  // Interpolated on the heap-bright scale: the heap's side of the threshold is the upper one.
  const double t = darkHeap ? 255 - threshold : threshold;
  const auto level = [darkHeap](unsigned char v) { return darkHeap ? 255.0 - v : double(v); };
  for (int y = 0; y < heapMask.rows; ++y) {
    const auto* m = heapMask.ptr<unsigned char>(y);
    int x0 = 0;
    while (x0 < heapMask.cols && !m[x0]) ++x0;
    if (x0 == heapMask.cols) {
      if (b.apexY >= 0) break;  // below the heap (the mask ends at the base line)
      continue;
    }
    int x1 = heapMask.cols - 1;
    while (!m[x1]) --x1;
    if (b.apexY < 0) b.apexY = y;
    const auto* row = gray.ptr<unsigned char>(y);
    // Where the gray level crosses the threshold, linearly interpolated between pixel centres;
    // the pixel edge (±0.5) when the two pixels do not straddle it (closed or filled pixels).
    double left = x0 - 0.5, right = x1 + 0.5;
    if (refine && x0 > 0) {
      const double out = level(row[x0 - 1]), in = level(row[x0]);
      if (out <= t && in > t) left = x0 - 1 + (t - out) / (in - out);
    }
    if (refine && x1 + 1 < heapMask.cols) {
      const double in = level(row[x1]), out = level(row[x1 + 1]);
      if (out <= t && in > t) right = x1 + (in - t) / (in - out);
    }
    b.left.emplace_back(left, y);
    b.right.emplace_back(right, y);
  }
  if (b.apexY < 0) throw std::runtime_error("no heap found: the heap mask is empty");
  return b;
}

std::vector<cv::Point2d> cropToFitWindow(const std::vector<cv::Point2d>& boundary, int baseY, int apexY, double from,
                                         double to) {
  // Heights are measured from the base line, the lower edge of row baseY − 1.
  const double base = baseY - 0.5, height = baseY - apexY;
  std::vector<cv::Point2d> kept;
  for (const auto& p : boundary) {
    const double h = base - p.y;
    if (h >= from * height && h <= to * height) kept.push_back(p);
  }
  return kept;
}

std::vector<cv::Point2d> insideImage(const std::vector<cv::Point2d>& boundary, int imageWidth) {
  std::vector<cv::Point2d> kept;
  for (const auto& p : boundary)
    if (p.x > 0 && p.x < imageWidth - 1) kept.push_back(p);
  return kept;
}

SideFit fitSide(std::span<const cv::Point2d> points, FitMethod method) {
  if (points.size() < 5)
    throw std::runtime_error("too few boundary points in the fit window (" + std::to_string(points.size()) +
                             ", need 5)");
  const LineFit f = method == FitMethod::huber ? fitHuber(points) : fitLeastSquares(points);
  SideFit s;
  s.angleDeg = reposeAngleDeg(f.slope);
  s.angleSeDeg = f.slopeSe / (1 + f.slope * f.slope) * 180 / std::numbers::pi;
  s.slope = f.slope;
  s.slopeSe = f.slopeSe;
  s.intercept = f.intercept;
  s.r2 = f.r2;
  s.rmsPx = f.rmsResidual;
  s.points = f.points;
  return s;
}

}  // namespace repose::image
