#pragma once

#include <opencv2/core/mat.hpp>

namespace repose::image::detail {

/// A per-thread CV_32S buffer for connected-component labels, reused from call to call: for a
/// 12-MP photo it is 48 MB, and allocating it afresh costs more in page faults than the labelling
/// itself (docs/IMAGE.md, "Speed").
cv::Mat& labelScratch();

}  // namespace repose::image::detail
