#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// One gnuplot data block ($name << EOD ... EOD): lines of whitespace-separated values.
std::string gnuplotDataBlock(const std::string& name, const std::vector<std::vector<double>>& rows);

/// Renders `script` with gnuplot into `png` and adds it to the section under `caption`; a plot
/// gnuplot cannot make is named in the section's text and in report["plot_errors"].
void addPlot(ReportSection& section, const std::string& caption, const std::string& script,
             const std::filesystem::path& png, nlohmann::json& report, int width = 800, int height = 520);

}  // namespace repose::cli
