#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "repose/image/heap_stages.h"

namespace repose::image {

namespace {

// The bounding box of the largest region, found on a reduced copy (cheap, only a guide).
cv::Rect largestRegionBox(const cv::Mat& mask) {
  const double scale = std::min(1.0, 800.0 / std::max(mask.cols, mask.rows));
  cv::Mat small;
  cv::resize(mask, small, {}, scale, scale, cv::INTER_AREA);
  cv::threshold(small, small, 0, 255, cv::THRESH_BINARY);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(small, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  if (best == 0) return {};
  const auto at = [&](int what) { return stats.at<int>(best, what) / scale; };
  cv::Rect box(static_cast<int>(std::floor(at(cv::CC_STAT_LEFT))), static_cast<int>(std::floor(at(cv::CC_STAT_TOP))),
               static_cast<int>(std::ceil(at(cv::CC_STAT_WIDTH) + 1 / scale)),
               static_cast<int>(std::ceil(at(cv::CC_STAT_HEIGHT) + 1 / scale)));
  return box & cv::Rect(0, 0, mask.cols, mask.rows);
}

// Vertical gray steps on a sample of columns: step(y, x) = mean of rows [y, y + k) minus mean of
// rows [y − k, y), through per-column prefix sums.
class RowSteps {
 public:
  RowSteps(const cv::Mat& gray, int k) : k_(k) {
    const int every = std::max(1, gray.cols / 500);
    for (int x = every / 2; x < gray.cols; x += every) columns_.push_back(x);
    const int n = static_cast<int>(columns_.size());
    prefix_ = cv::Mat::zeros(gray.rows + 1, n, CV_32S);  // ≤ 255 · rows: fits
    for (int y = 0; y < gray.rows; ++y) {
      const auto* g = gray.ptr<unsigned char>(y);
      const int* p = prefix_.ptr<int>(y);
      int* q = prefix_.ptr<int>(y + 1);
      for (int i = 0; i < n; ++i) q[i] = p[i] + g[columns_[i]];
    }
  }
  int columnCount() const { return static_cast<int>(columns_.size()); }
  int column(int i) const { return columns_[i]; }
  /// Valid for k ≤ y ≤ rows − k.
  double step(int y, int i) const {
    return (prefix_.at<int>(y + k_, i) - 2 * prefix_.at<int>(y, i) + prefix_.at<int>(y - k_, i)) / double(k_);
  }
  /// Share of sampled columns with |step| ≥ limit, and the summed |step|.
  std::pair<double, double> row(int y, double limit) const {
    const int *a = prefix_.ptr<int>(y - k_), *b = prefix_.ptr<int>(y), *c = prefix_.ptr<int>(y + k_);
    int strong = 0;
    double sum = 0;
    for (int i = 0; i < columnCount(); ++i) {
      const double s = std::abs(c[i] - 2 * b[i] + a[i]) / double(k_);
      strong += s >= limit;
      sum += s;
    }
    return {double(strong) / columnCount(), sum};
  }

 private:
  int k_;
  std::vector<int> columns_;
  cv::Mat prefix_;
};

// The heap-class and background-class mean gray levels, on a sample of pixels.
double classContrast(const cv::Mat& mask, const cv::Mat& gray) {
  const int every = std::max(1, std::min(gray.cols, gray.rows) / 500);
  double sum[2] = {0, 0};
  long count[2] = {0, 0};
  for (int y = 0; y < gray.rows; y += every) {
    const auto* g = gray.ptr<unsigned char>(y);
    const auto* m = mask.ptr<unsigned char>(y);
    for (int x = 0; x < gray.cols; x += every) {
      const int c = m[x] ? 1 : 0;
      sum[c] += g[x], ++count[c];
    }
  }
  if (count[0] == 0 || count[1] == 0) return 0;
  return std::abs(sum[1] / count[1] - sum[0] / count[0]);
}

}  // namespace

BaseLine findBaseLine(const cv::Mat& filledMask, const cv::Mat& gray) {
  const cv::Rect region = largestRegionBox(filledMask);
  if (region.area() == 0) throw std::runtime_error("no heap found: the image has no heap-coloured region");
  const int h = gray.rows;
  // Averaging over k rows keeps pixel noise and texture below the limit; a fifth of the
  // heap/background contrast still sees a plate of modest contrast.
  const int k = std::max(4, h / 100);
  const double limit = std::max(8.0, 0.2 * classContrast(filledMask, gray));
  const RowSteps steps(gray, k);

  // The base is the uppermost row-wide edge below the heap's top (a plate's top edge; its front
  // face or the table below it may give further edges lower down). Row-wide: more than half as
  // many columns as the strongest edge, and at least 5 % of all.
  const int from = std::max(k, region.y + region.height / 10);
  std::vector<double> fraction(h, 0.0);
  double strongest = 0;
  for (int y = from; y + k <= h; ++y) strongest = std::max(strongest, fraction[y] = steps.row(y, limit).first);
  if (strongest >= 0.05) {
    int y = from;
    while (fraction[y] < 0.5 * strongest) ++y;
    // The first crossing lies up to k rows above the edge (a blurred or partly covered step);
    // the edge itself is where the summed step is largest (the k-row difference peaks there).
    double bestMagnitude = -1;
    int edge = y;
    for (int i = y; i <= std::min(h - k, y + 2 * k); ++i) {
      const double magnitude = steps.row(i, limit).second;
      if (magnitude > bestMagnitude) bestMagnitude = magnitude, edge = i;
    }
    // A plate (or floor edge) shows as a step also beside the heap, where the row just above the
    // edge is background; a heap standing on a plain floor only has a step under itself.
    int beside = 0, besideStrong = 0;
    const auto* above = filledMask.ptr<unsigned char>(std::max(0, edge - 1));
    for (int i = 0; i < steps.columnCount(); ++i)
      if (!above[steps.column(i)]) {
        ++beside;
        if (std::abs(steps.step(edge, i)) >= limit) ++besideStrong;
      }
    return {edge, beside > 0 && 2 * besideStrong >= beside};
  }
  // No edge: the region's own lowest row, found on the full-resolution mask.
  int y = std::min(filledMask.rows, region.y + region.height + 1);
  while (y > 0 && cv::countNonZero(filledMask.row(y - 1).colRange(region.x, region.x + region.width)) == 0) --y;
  return {y, false};
}

}  // namespace repose::image
