#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "material_summary.h"

// What `repose material` writes: the material file `repose simulate` reads (schema in
// docs/MATERIAL.md), a Markdown report laid out like the paper's Tables 2–5, and a plain table
// for the terminal.
namespace repose::cli {

/// The material document (format "repose-material/1"). Only measured quantities appear; NaN
/// p values (statistics not available, n too small) are written as null.
nlohmann::ordered_json materialJson(const MaterialSummary& m, const MaterialTests& tests);

/// A Markdown report: one table per test, with n, mean, SD, min, max, the normality p values
/// and the rows removed as outliers.
std::string materialReportMarkdown(const MaterialSummary& m, const MaterialTests& tests);

/// The same quantities as a fixed-width table for the terminal.
std::string materialTable(const MaterialSummary& m);

}  // namespace repose::cli
