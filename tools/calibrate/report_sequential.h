#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// "Sequential search" (docs/SEQUENTIAL.md): how the search ran and why it stopped; the
/// convergence (one line per surrogate fit: the chosen point, its prediction, the probability
/// of being within the tolerance, the band's share of the box); every run; the band of
/// settings consistent with the target on the plane of the two most influential factors, with
/// the runs and the chosen point; and the convergence against the number of runs.
ReportSection sequentialSection(nlohmann::json& report, const std::filesystem::path& plots);

}  // namespace repose::cli
