#include "view_json.h"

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
  return {{"views", views},
          {"mean_deg", m.meanDeg},
          {"left_mean_deg", m.leftMeanDeg},
          {"right_mean_deg", m.rightMeanDeg},
          {"spread_deg", m.spreadDeg}};
}

}  // namespace repose::cli
