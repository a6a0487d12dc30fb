#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// The band's held factors in words, "C = 0.39, D = 0.1" (empty when the plane holds them all).
std::string bandFixedFactors(const nlohmann::json& band);

/// The band of settings consistent with the target (calibration_band.h's bandJson) as a plot:
/// for two factors the band shaded on their plane with the model's target contour, the runs
/// (`runs`: plane values then the response) and the chosen point; for one factor the predicted
/// mean with its band against the factor, the target, the runs and the chosen point
/// (`chosenPredicted` its prediction). Labels come from `factors` (report.json's).
void addBandPlot(ReportSection& section, const nlohmann::json& band, const std::vector<std::vector<double>>& runs,
                 const std::vector<double>& chosenOnPlane, const nlohmann::json& chosenPredicted,
                 const nlohmann::json& factors, double target, const std::filesystem::path& png, nlohmann::json& report,
                 const std::string& caption);

}  // namespace repose::cli
