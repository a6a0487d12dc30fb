#include "synthetic_outline.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace repose::image::detail {

namespace {

constexpr int kSubRows = 16;

}  // namespace

double HeapOutline::halfWidth(double y, double cot) const {
  const double h = baseY - y;
  // The flank in the row form the drawing has always used (the same bits as before caps existed).
  const bool onFlank = h > toePx && !(capPx > 0 && h > height - capPx);
  return onFlank ? (y - flankApexY) * cot : halfWidthAbove(h, cot);
}

double HeapOutline::halfWidthAbove(double h, double cot) const {
  if (h <= 0) return -1;
  // Cap: h = top − a·u², tangent to the flank (slope tan θ) where the cap begins, level at u = 0.
  if (capPx > 0 && h > height - capPx) {
    const double top = height - capPx / 2;
    return h > top ? -1 : cot * std::sqrt(2 * capPx * (top - h));
  }
  // Toe: h = c·(u_end − u)², tangent to the flank at h = toePx and to the base at u_end.
  if (toePx > 0 && h < toePx) return cot * (height + toePx - 2 * std::sqrt(h * toePx));
  return (height - h) * cot;
}

bool HeapOutline::contains(cv::Point2d p) const {
  return halfWidth(p.y, p.x < apexX ? cotL : cotR) >= std::abs(p.x - apexX);
}

std::vector<cv::Point2d> HeapOutline::side(bool left) const {
  std::vector<cv::Point2d> points;
  const double cot = left ? cotL : cotR;
  for (double y = topY(); y < baseY; y += 0.25) {
    const double w = halfWidth(y, cot);
    if (w >= 0) points.emplace_back(left ? apexX - w : apexX + w, y);
  }
  return points;
}

void drawOutlineCoverage(cv::Mat& cover, const HeapOutline& h) {
  const int y0 = std::max(0, static_cast<int>(std::floor(h.topY() + 0.5)));
  const int y1 = std::min(cover.rows - 1, static_cast<int>(std::ceil(h.baseY + 0.5)));
  for (int y = y0; y <= y1; ++y) {
    auto* row = cover.ptr<float>(y);
    for (int s = 0; s < kSubRows; ++s) {
      // Per sub-row, the overlap of the heap's interval [xl, xr] with each pixel's [i − ½, i + ½].
      const double yy = y - 0.5 + (s + 0.5) / kSubRows;
      if (yy < h.topY() || yy >= h.baseY) continue;
      const double wl = h.halfWidth(yy, h.cotL), wr = h.halfWidth(yy, h.cotR);
      if (wl < 0 || wr < 0) continue;
      const double xl = std::max(-0.5, h.apexX - wl);
      const double xr = std::min(cover.cols - 0.5, h.apexX + wr);
      const int i0 = static_cast<int>(std::floor(xl + 0.5)), i1 = static_cast<int>(std::floor(xr + 0.5));
      for (int i = i0; i <= std::min(i1, cover.cols - 1); ++i) {
        const double overlap = std::min(xr, i + 0.5) - std::max(xl, i - 0.5);
        if (overlap > 0) row[i] += static_cast<float>(overlap / kSubRows);
      }
    }
  }
}

cv::Mat ellipseCoverage(cv::Size size, const std::vector<cv::RotatedRect>& shapes) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  for (const auto& e : shapes) cv::ellipse(m, e, cv::Scalar(255), cv::FILLED, cv::LINE_AA);
  cv::Mat f;
  m.convertTo(f, CV_32F, 1.0 / 255);
  return f;
}

}  // namespace repose::image::detail
