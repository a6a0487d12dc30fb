#pragma once

#include <nlohmann/json.hpp>

#include "repose/image/render_views.h"

namespace repose::cli {

/// The image measurement of a simulated heap as it goes into result.json:
///   {"views": [{"azimuth_deg", "left_deg", "right_deg", "mean_deg", "left_se_deg", "right_se_deg",
///               "mean_se_deg", "left_r2", "right_r2",
///               "height_px", "base_width_px", "warnings"}, ...],
///    "n_views", "mean_deg", "left_mean_deg", "right_mean_deg",
///    "sd_deg" (SD of the views' mean angles), "se_deg" (sd / √n_views; null for one view),
///    "span_deg" (largest minus smallest view)}
nlohmann::json viewsToJson(const image::MultiViewMeasurement& m);

}  // namespace repose::cli
