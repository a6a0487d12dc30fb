#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "repose/doe/analysis.h"
#include "repose/doe/optimize.h"

// JSON forms of libdoe results for `repose analyze`, `repose optimize` and `repose design`.
namespace repose::cli {

/// A number, or null where it is NaN or infinite (JSON has neither).
nlohmann::json jsonNumber(double v);

/// {"coefficients": [...], "coefficients_actual": [...], "anova": [...], "fit": {...}, "effects": [...],
///  "factors": [...], "curvature_tested": bool, "no_intercept_origin": null, "actual" or "coded"}.
nlohmann::json analysisJson(const doe::Analysis& a);

/// The model file: {"format": "repose-response-model", "version": 1, "response", "factors":
/// [{name, low, high}], "terms": [{name, powers}], "coded_coefficients", "observed_min", "observed_max"}.
nlohmann::json modelJson(const doe::ResponseModel& m);
/// Reads a model file written by modelJson; errors name the file and the key.
doe::ResponseModel readModelFile(const std::filesystem::path& file);

}  // namespace repose::cli
