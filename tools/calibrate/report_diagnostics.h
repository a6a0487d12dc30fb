#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// "Model diagnostics", as Design-Expert's: for the response-surface model and the screening
/// model (where they ran), the normal probability plot of the residuals, residuals against the
/// predicted values and predicted against actual, as gnuplot PNGs in `plots`
/// (<stage>-normal.png, <stage>-residuals.png, <stage>-predicted.png). From report.json's
/// <stage>/residuals (fitted and residual per run).
ReportSection diagnosticsSection(nlohmann::json& report, const std::filesystem::path& plots);

}  // namespace repose::cli
