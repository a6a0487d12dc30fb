#include <algorithm>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "label_scratch.h"
#include "repose/image/heap_stages.h"

namespace repose::image {

int defaultCloseKernelPx(cv::Size size) {
  return std::max(3, (std::min(size.width, size.height) / 200) | 1);
}

void closeAndFillHoles(const cv::Mat& heapMask, int kernelPx, cv::Mat& filled) {
  if (kernelPx < 1)
    throw std::invalid_argument("closing kernel must be at least 1 px, got " + std::to_string(kernelPx));
  // A square kernel: separable, so the cost does not grow with its size, and a closing with any
  // convex kernel leaves the straight flanks of a heap where they are.
  if (kernelPx > 1)
    cv::morphologyEx(heapMask, filled, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, {kernelPx, kernelPx}));
  else
    heapMask.copyTo(filled);
  // Holes: background regions (4-connected, the complement of 8-connected heap regions) that do
  // not touch the image border.
  thread_local cv::Mat background;
  cv::bitwise_not(filled, background);
  cv::Mat& labels = detail::labelScratch();
  const int n = cv::connectedComponents(background, labels, 4, CV_32S);
  std::vector<unsigned char> outside(n, 0);
  outside[0] = 1;  // label 0 is the heap class itself
  const int h = labels.rows, w = labels.cols;
  for (int x = 0; x < w; ++x) outside[labels.at<int>(0, x)] = outside[labels.at<int>(h - 1, x)] = 1;
  for (int y = 0; y < h; ++y) outside[labels.at<int>(y, 0)] = outside[labels.at<int>(y, w - 1)] = 1;
  for (int y = 0; y < h; ++y) {
    const int* l = labels.ptr<int>(y);
    auto* f = filled.ptr<unsigned char>(y);
    for (int x = 0; x < w; ++x)
      if (!outside[l[x]]) f[x] = 255;
  }
}

}  // namespace repose::image
