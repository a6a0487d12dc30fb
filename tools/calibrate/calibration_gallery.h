#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// The report's sections of pictures: the target photos (report.json target/photos), then the
/// verification runs' rendered heaps (verification/runs), one view per run labelled with every
/// view's measured angle and linked to the run's result.json and full-size views (paths relative
/// to the workdir), as thumbnails written to `plots` (photo-<n>.png, heap-<seed>-<azimuth>.png). They say plainly,
/// and how to turn them on, when the target did not come from photos or the runs were not
/// rendered. A picture that cannot be read is named in the text and in report["plot_errors"].
std::vector<ReportSection> heapGallerySections(nlohmann::json& report, const std::filesystem::path& workdir,
                                               const std::filesystem::path& plots);

}  // namespace repose::cli
