#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace repose::cli {

/// Writes WORKDIR/report.json (the numbers, as built by `repose calibrate`), report.md and a
/// self-contained report.html (plots made by gnuplot, embedded as base64 PNG) with the paper's
/// tables: design and responses, ANOVA, fitted equations in coded and actual units, verification.
/// The plots also stay in WORKDIR/plots/. A plot gnuplot cannot make is named in the report.
void writeReport(const std::filesystem::path& workdir, nlohmann::json& report);

}  // namespace repose::cli
