#include "label_scratch.h"

namespace repose::image::detail {

cv::Mat& labelScratch() {
  thread_local cv::Mat labels;
  return labels;
}

}  // namespace repose::image::detail
