#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// A design's runs (designJson) as a table: the factors, the response the stage fitted and,
/// beside it, the replicate fills, the image angle's standard error over the views and the
/// other angle, so that the two angles can be compared run by run. `first` heads the run column.
ReportTable designTable(const std::string& title, const nlohmann::json& design, const nlohmann::json& factors,
                        const std::string& first = "run");

}  // namespace repose::cli
