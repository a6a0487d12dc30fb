#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration_stages.h"
#include "repose/doe/analysis.h"

// The calibration report's JSON form of each stage's numbers (docs/CALIBRATE.md).
namespace repose::cli {

/// {"factors": [names], "response": "image" | "geometric", "runs": [{"x": [actual values],
/// "y": mean response, "values": [response per replicate], "seeds": [fill seed per replicate],
/// "geometric_deg", "image_deg", "image_sd_deg", "image_se_deg": [per replicate, null where not
/// measured]}]}, one entry per design point.
nlohmann::json designJson(const std::vector<doe::Factor>& factors, const std::vector<DesignPoint>& points,
                          const std::string& response);

/// A run's angles from its result.json (an image SD written as "spread_deg" by older versions
/// is read too).
RunAngles runAngles(const nlohmann::json& result);
/// analysisJson (coefficients, coefficients_actual, anova, fit, effects) is in doe_json.h.
nlohmann::json targetJson(const TargetSample& t);
/// {mean_deg, sd_deg, target_deg, target_sd_deg, target_n, F, p_F, p_F_two_sided, t, df, p_t, ...}.
nlohmann::json verificationJson(const Verification& v, const std::vector<double>& values,
                                const std::vector<unsigned>& seeds, const TargetSample& t, double alpha);

/// One verification run for the report's heap gallery: {"seed", "run" ("runs/<hash>"),
/// "geometric_deg", "image_deg", "image_sd_deg", "image_se_deg" (null when not rendered),
/// "image_error" (when rendering failed),
/// "views": [{"azimuth_deg", "left_deg", "right_deg", "mean_deg", "file" ("runs/<hash>/heap_<az>.png",
/// relative to the workdir; only when the file is there)}]}.
nlohmann::json heapRunJson(unsigned seed, const std::string& hash, const nlohmann::json& result,
                           const std::filesystem::path& workdir);

}  // namespace repose::cli
