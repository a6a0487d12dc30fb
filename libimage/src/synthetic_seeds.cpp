#include "synthetic_seeds.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace repose::image::detail {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

// Seeds along one side, one every 0.5–0.8 seed lengths of arc.
void outlineSeeds(const HeapOutline& outline, bool left, double length, std::mt19937& rng,
                  std::vector<cv::RotatedRect>& seeds) {
  std::uniform_real_distribution<double> u(0, 1);
  const auto curve = outline.side(left);
  const double width = length / 2;
  double arc = 0, next = 0.65 * length * u(rng);
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const cv::Point2d step = curve[i] - curve[i - 1];
    const double segment = std::hypot(step.x, step.y);
    if (segment == 0) continue;
    const cv::Point2d tangent = step / segment;
    // Towards the inside: the left side's outline runs down and to the left from the apex.
    const cv::Point2d inward = left ? cv::Point2d(tangent.y, -tangent.x) : cv::Point2d(-tangent.y, tangent.x);
    for (; next <= arc + segment; next += length * (0.5 + 0.3 * u(rng))) {
      const cv::Point2d on = curve[i - 1] + tangent * (next - arc);
      const cv::Point2d centre = on + inward * (0.25 * width * u(rng));
      const double angle = std::atan2(tangent.y, tangent.x) * kDeg + 80 * (u(rng) - 0.5);
      seeds.emplace_back(cv::Point2f(static_cast<float>(centre.x), static_cast<float>(centre.y)),
                         cv::Size2f(static_cast<float>(length), static_cast<float>(width)), static_cast<float>(angle));
    }
    arc += segment;
  }
}

}  // namespace

void drawHeapSeeds(const HeapOutline& outline, const SeedLook& look, std::mt19937& rng, cv::Mat& cover,
                   cv::Mat& level) {
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> spread(0, 1);
  std::vector<cv::RotatedRect> rim;
  outlineSeeds(outline, true, look.lengthPx, rng, rim);
  outlineSeeds(outline, false, look.lengthPx, rng, rim);
  cv::Mat rimCover = ellipseCoverage(cover.size(), rim);
  // Seeds rest on the plate: nothing of them below the base line (a pixel edge).
  const int firstBelow = std::clamp(static_cast<int>(std::ceil(outline.baseY)), 0, cover.rows);
  rimCover.rowRange(firstBelow, cover.rows).setTo(0);
  cv::max(cover, rimCover, cover);

  // The inside: twice as many seeds as would tile the heap's area, at random places.
  const double reach = outline.height + outline.toePx;
  const double left = outline.apexX - reach * outline.cotL, right = outline.apexX + reach * outline.cotR;
  const double area = 0.5 * reach * (right - left);
  const double seedArea = std::numbers::pi / 4 * look.lengthPx * look.lengthPx / 2;
  std::vector<cv::RotatedRect> inside;
  for (int i = 0, n = static_cast<int>(2 * area / seedArea); i < n; ++i) {
    const cv::Point2d c(left + (right - left) * u(rng), outline.topY() + (outline.baseY - outline.topY()) * u(rng));
    if (!outline.contains(c)) continue;
    inside.emplace_back(cv::Point2f(static_cast<float>(c.x), static_cast<float>(c.y)),
                        cv::Size2f(static_cast<float>(look.lengthPx), static_cast<float>(look.lengthPx / 2)),
                        static_cast<float>(180 * u(rng)));
  }
  // The inside first, the outline's seeds on top: they are the ones seen against the background.
  inside.insert(inside.end(), rim.begin(), rim.end());
  for (const auto& s : inside) {
    const double gray = look.heapLevel + 0.05 * look.contrast * spread(rng);
    cv::ellipse(level, s, cv::Scalar(gray), cv::FILLED, cv::LINE_8);
    const cv::RotatedRect stripe(s.center, cv::Size2f(0.8f * s.size.width, 0.22f * s.size.height), s.angle);
    cv::ellipse(level, stripe, cv::Scalar(look.heapLevel + 0.35 * look.contrast * (0.6 + 0.8 * u(rng))), cv::FILLED,
                cv::LINE_8);
  }
}

}  // namespace repose::image::detail
