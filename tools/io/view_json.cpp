#include "view_json.h"

#include <algorithm>
#include <cmath>

namespace repose::cli {

nlohmann::json viewsToJson(const image::MultiViewMeasurement& m) {
  nlohmann::json views = nlohmann::json::array();
  for (const auto& v : m.views) {
    const auto& h = v.measurement;
    views.push_back({{"azimuth_deg", v.azimuthDeg},
                     {"left_deg", h.leftDeg},
                     {"right_deg", h.rightDeg},
                     {"mean_deg", h.meanDeg},
                     {"left_se_deg", h.left.angleSeDeg},
                     {"right_se_deg", h.right.angleSeDeg},
                     {"mean_se_deg", h.meanSeDeg},
                     {"left_r2", h.left.r2},
                     {"right_r2", h.right.r2},
                     {"height_px", h.heightPx},
                     {"base_width_px", h.baseWidthPx},
                     {"warnings", h.warnings}});
  }
  // The views are samples of one heap's angle around its axis: their SD and the standard error
  // of their mean are the image angle's uncertainty for this heap; the span flags a lopsided one.
  double lowest = 0, highest = 0;
  for (std::size_t i = 0; i < m.views.size(); ++i) {
    const double v = m.views[i].measurement.meanDeg;
    lowest = i == 0 ? v : std::min(lowest, v);
    highest = i == 0 ? v : std::max(highest, v);
  }
  const auto n = m.views.size();
  return {{"views", views},
          {"n_views", n},
          {"mean_deg", m.meanDeg},
          {"left_mean_deg", m.leftMeanDeg},
          {"right_mean_deg", m.rightMeanDeg},
          {"sd_deg", m.spreadDeg},
          {"se_deg", n > 1 ? nlohmann::json(m.spreadDeg / std::sqrt(static_cast<double>(n))) : nlohmann::json()},
          {"span_deg", highest - lowest}};
}

}  // namespace repose::cli
