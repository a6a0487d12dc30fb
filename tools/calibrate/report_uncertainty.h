#pragma once

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// "Uncertainty": the fitted surface's prediction at the chosen point with its confidence and
/// prediction intervals (report.json surface/uncertainty), and alternative points along the
/// target curve, each with its prediction interval. Says so when the surface was skipped.
ReportSection uncertaintySection(const nlohmann::json& report);

}  // namespace repose::cli
