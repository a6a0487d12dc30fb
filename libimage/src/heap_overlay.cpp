#include "repose/image/heap_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace repose::image {

namespace {

cv::Point toPixel(double x, double y) {
  return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
}

// x on a fitted line y = k·x + b at row y.
double xAt(const SideFit& f, double y) {
  return f.slope != 0 ? (y - f.intercept) / f.slope : 0;
}

}  // namespace

cv::Mat drawMeasurementOverlay(const cv::Mat& image, const HeapMeasurement& m) {
  cv::Mat out;
  if (image.channels() == 1)
    cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  else if (image.channels() == 4)
    cv::cvtColor(image, out, cv::COLOR_BGRA2BGR);
  else
    out = image.clone();
  const int thick = std::max(1, std::min(out.cols, out.rows) / 400);
  const cv::Scalar yellow(0, 255, 255), cyan(255, 255, 0), red(0, 0, 255), blue(255, 64, 0);

  for (const auto* curve : {&m.leftBoundary, &m.rightBoundary}) {
    std::vector<cv::Point> pts;
    pts.reserve(curve->size());
    for (const auto& p : *curve) pts.push_back(toPixel(p.x, p.y));
    cv::polylines(out, pts, false, yellow, thick, cv::LINE_AA);
  }
  cv::line(out, {0, m.baseY}, {out.cols - 1, m.baseY}, blue, thick, cv::LINE_AA);
  for (int y : {m.fitTopY, m.fitBottomY}) cv::line(out, {0, y}, {out.cols - 1, y}, cyan, thick, cv::LINE_AA);
  for (const auto* f : {&m.left, &m.right})
    if (f->slope != 0)
      cv::line(out, toPixel(xAt(*f, m.baseY), m.baseY), toPixel(xAt(*f, m.apexY), m.apexY), red, thick, cv::LINE_AA);

  char text[96];
  std::snprintf(text, sizeof text, "left %.2f  right %.2f  mean %.2f deg", m.leftDeg, m.rightDeg, m.meanDeg);
  const double scale = std::max(0.5, out.rows / 900.0);
  cv::putText(out, text, {10 * thick, static_cast<int>(30 * scale)}, cv::FONT_HERSHEY_SIMPLEX, scale, red, thick + 1,
              cv::LINE_AA);
  return out;
}

}  // namespace repose::image
