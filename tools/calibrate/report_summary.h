#pragma once

#include <nlohmann/json.hpp>

#include "report_section.h"

// The first pages of the calibration report: the answer, then the factors (docs/CALIBRATE.md "Report").
namespace repose::cli {

/// "Summary": the response and target; the calibrated values by physical name, key and unit,
/// each calibrated or held at its centre and why; the verification's verdict (within the
/// tolerance or not, F and Welch); the other angle of the verification heaps, flagged when it
/// misses the target; the surface's prediction interval against the verified mean; failed runs.
ReportSection summarySection(const nlohmann::json& report);

/// "Factors": name, physical meaning, key, unit, low and high with their coded levels, and the
/// response surface's box in coded levels.
ReportSection factorSection(const nlohmann::json& report);

}  // namespace repose::cli
