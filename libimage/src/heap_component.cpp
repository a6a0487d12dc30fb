#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "label_scratch.h"
#include "repose/image/heap_stages.h"

namespace repose::image {

void selectHeap(const cv::Mat& filledMask, int baseY, cv::Mat& heap) {
  if (baseY <= 0 || baseY > filledMask.rows)
    throw std::runtime_error("base line y=" + std::to_string(baseY) + " is outside the image (height " +
                             std::to_string(filledMask.rows) + ")");
  const cv::Mat above = filledMask.rowRange(0, baseY);
  // A view into the full-size scratch buffer: same buffer as the hole filling, no reallocation.
  cv::Mat& scratch = detail::labelScratch();
  scratch.create(filledMask.size(), CV_32S);
  cv::Mat labels = scratch.rowRange(0, baseY);
  const int n = cv::connectedComponents(above, labels, 8, CV_32S);
  // Standing on the base: a pixel within 1 % of the image height above the base line (a plate
  // edge found by gray level may sit a row or two below the binarised heap).
  const int tolerance = std::max(2, filledMask.rows / 100);
  std::vector<unsigned char> onBase(n, 0);
  for (int y = std::max(0, baseY - tolerance); y < baseY; ++y) {
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) onBase[l[x]] = 1;
  }
  std::vector<long> area(n, 0);
  for (int y = 0; y < baseY; ++y) {
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) ++area[l[x]];
  }
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (onBase[i] && (best == 0 || area[i] > area[best])) best = i;
  if (best == 0)
    throw std::runtime_error("no heap found: no region stands on the base line at y=" + std::to_string(baseY));
  heap.create(filledMask.size(), CV_8U);
  heap.rowRange(baseY, heap.rows).setTo(0);
  cv::Mat part = heap.rowRange(0, baseY);
  cv::compare(labels, best, part, cv::CMP_EQ);
  int top = 0;
  while (top < baseY && cv::countNonZero(part.row(top)) == 0) ++top;
  if (baseY - top < 10)
    throw std::runtime_error("no heap found: the region on the base line is only " + std::to_string(baseY - top) +
                             " px high");
}

}  // namespace repose::image
