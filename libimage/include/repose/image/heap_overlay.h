#pragma once

#include <opencv2/core/mat.hpp>

#include "repose/image/heap_profile.h"

namespace repose::image {

/// A BGR copy of `image` with the measurement drawn on it: the silhouette boundary (yellow), the
/// fit window (two horizontal lines, cyan), the base line (blue), the fitted lines (red, extended
/// from base to apex) and the angles as text.
cv::Mat drawMeasurementOverlay(const cv::Mat& image, const HeapMeasurement& m);

}  // namespace repose::image
