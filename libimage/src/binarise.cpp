#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "repose/image/heap_stages.h"

namespace repose::image {

void toGray(const cv::Mat& image, cv::Mat& gray) {
  if (image.empty()) throw std::runtime_error("empty image (no pixels)");
  if (image.depth() != CV_8U) throw std::runtime_error("unsupported pixel type: 8-bit images only");
  switch (image.channels()) {
    case 1:
      gray = image;
      return;
    case 3:
      cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
      return;
    case 4:
      cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
      return;
    default:
      throw std::runtime_error("unsupported image: " + std::to_string(image.channels()) + " channels");
  }
}

double binarise(const cv::Mat& gray, const MeasureOptions& o, cv::Mat& bright) {
  switch (o.threshold) {
    case ThresholdMethod::otsu:
      return cv::threshold(gray, bright, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    case ThresholdMethod::triangle:
      return cv::threshold(gray, bright, 0, 255, cv::THRESH_BINARY | cv::THRESH_TRIANGLE);
    case ThresholdMethod::fixed:
      return cv::threshold(gray, bright, o.fixedThreshold, 255, cv::THRESH_BINARY);
    case ThresholdMethod::adaptive: {
      int block = o.adaptiveBlockPx > 0 ? o.adaptiveBlockPx : std::min(gray.cols, gray.rows) / 4;
      block = std::max(3, block | 1);
      cv::adaptiveThreshold(gray, bright, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY, block, o.adaptiveOffset);
      return -1;
    }
  }
  throw std::invalid_argument("unknown threshold method");
}

bool heapIsDark(const cv::Mat& bright, Polarity polarity) {
  if (polarity == Polarity::darkHeap) return true;
  if (polarity == Polarity::lightHeap) return false;
  // The heap stands on the base and its apex is below the top edge, so the top row and the upper
  // half of both side columns see background (a plate or floor may fill the bottom rows).
  const int upper = std::max(1, bright.rows / 2);
  const long brightCount = cv::countNonZero(bright.row(0)) + cv::countNonZero(bright.col(0).rowRange(0, upper)) +
                           cv::countNonZero(bright.col(bright.cols - 1).rowRange(0, upper));
  const long total = bright.cols + 2L * upper;
  return 2 * brightCount > total;
}

}  // namespace repose::image
