#pragma once

#include <nlohmann/json.hpp>

// What the report's sections need to know of the strategy that made report.json: the paper's
// stages (screening names the calibrated factors) or the sequential search (its own factors).
namespace repose::cli {

/// Whether report.json comes from "strategy": "sequential".
bool isSequentialReport(const nlohmann::json& report);

/// The names of the factors the calibration set (the others stay at their centre): screening's
/// significant factors, or the factors the sequential search covered.
nlohmann::json calibratedFactorNames(const nlohmann::json& report);

}  // namespace repose::cli
