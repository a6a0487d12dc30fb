#include "clump_preview.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace repose::cli {

namespace {

struct View {
  int right, up, depth;  // axes shown horizontally, vertically and towards the viewer
  const char* label;
};

// Draws one orthographic view with its origin (the box's lower corner in the view's axes) at
// pixel `corner` (top-left of the panel), `scale` pixels per metre.
void drawView(cv::Mat& image, const dem::ClumpShape& shape, const View& v, const Eigen::Vector3d& lower,
              const Eigen::Vector3d& upper, cv::Point corner, double scale) {
  auto toPixel = [&](double a, double b) {
    return cv::Point2d(corner.x + (a - lower[v.right]) * scale, corner.y + (upper[v.up] - b) * scale);
  };
  std::vector<std::size_t> order(shape.radii.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return shape.centres[a][v.depth] < shape.centres[b][v.depth]; });
  const double span = std::max(upper[v.depth] - lower[v.depth], 1e-12);
  constexpr int shift = 4;  // sub-pixel precision of the circles
  for (std::size_t i : order) {
    const auto& c = shape.centres[i];
    const double nearness = std::clamp((c[v.depth] - lower[v.depth]) / span, 0.0, 1.0);
    const cv::Scalar fill(60 + 120 * nearness, 120 + 110 * nearness, 170 + 80 * nearness);  // BGR, warm
    const cv::Point2d p = toPixel(c[v.right], c[v.up]);
    const cv::Point centre(static_cast<int>(p.x * (1 << shift)), static_cast<int>(p.y * (1 << shift)));
    const int radius = static_cast<int>(shape.radii[i] * scale * (1 << shift));
    cv::circle(image, centre, radius, fill, cv::FILLED, cv::LINE_AA, shift);
    cv::circle(image, centre, radius, cv::Scalar(40, 50, 60), 1, cv::LINE_AA, shift);
  }
  cv::rectangle(image, toPixel(lower[v.right], upper[v.up]), toPixel(upper[v.right], lower[v.up]),
                cv::Scalar(0, 0, 220), 1, cv::LINE_AA);
  cv::putText(image, v.label, cv::Point(corner.x, corner.y - 8), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
}

}  // namespace

std::vector<unsigned char> clumpPreviewPng(const dem::ClumpShape& shape, const Eigen::Vector3d& lower,
                                           const Eigen::Vector3d& upper, const std::string& caption) {
  const Eigen::Vector3d size = upper - lower;
  const double scale = 640 / size.maxCoeff();  // pixels per metre: the longest side 640 px
  const int margin = 40;
  const int wx = static_cast<int>(size.x() * scale), wy = static_cast<int>(size.y() * scale),
            wz = static_cast<int>(size.z() * scale);
  const cv::Size canvas(3 * margin + std::max(wx, wy) + std::max(wy, wz), 3 * margin + wy + wz + 30);
  cv::Mat image(canvas, CV_8UC3, cv::Scalar(255, 255, 255));
  drawView(image, shape, {0, 1, 2, "top (x-y)"}, lower, upper, {margin, margin}, scale);
  drawView(image, shape, {0, 2, 1, "side (x-z)"}, lower, upper, {margin, 2 * margin + wy}, scale);
  drawView(image, shape, {1, 2, 0, "end (y-z)"}, lower, upper, {2 * margin + std::max(wx, wy), 2 * margin + wy}, scale);
  cv::putText(image, caption, cv::Point(margin, canvas.height - 15), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0),
              1, cv::LINE_AA);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw std::runtime_error("cannot encode the preview PNG");
  return png;
}

}  // namespace repose::cli
