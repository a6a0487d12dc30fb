#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "repose/image/heap_profile.h"

// Reports of `repose measure`: one result per photo (a measurement or an error), as JSON, CSV or
// a human table, with the batch summary of Table 5 (n, mean, SD, min, max per angle).
namespace repose::cli {

struct PhotoResult {
  std::string file;
  /// Set when the photo was measured.
  std::optional<image::HeapMeasurement> measurement;
  /// One-line reason when it was not.
  std::string error;
};

/// Scale for the millimetre columns; unset = pixels only.
using PxPerMm = std::optional<double>;

/// {"results":[...],"summary":{...}}: each result {"file","left_deg","right_deg","mean_deg","mean_se_deg",
/// "left":{"angle_deg","angle_se_deg","slope","slope_se","intercept_px","r2","rms_px","points"},
/// "right":{...},"height_px","base_width_px",["height_mm","base_width_mm"],
/// "base_y_px","apex_y_px","fit_window_y_px":[top,bottom],"plate_found","dark_heap","threshold",
/// "warnings":[...]} or {"file","error"}; summary {"n","failed","left_deg"|"right_deg"|"mean_deg":
/// {"n","mean","sd","min","max"}} (sd null for n < 2, all null for n = 0).
nlohmann::ordered_json measureReportJson(const std::vector<PhotoResult>& results, PxPerMm pxPerMm);

/// One CSV row per photo, header first; failed photos have only `file` and `error`.
std::string measureReportCsv(const std::vector<PhotoResult>& results, PxPerMm pxPerMm);

/// A table of the photos (each angle with its standard error), their warnings and errors, and the
/// summary.
void printMeasureTable(std::ostream& out, const std::vector<PhotoResult>& results, PxPerMm pxPerMm);

}  // namespace repose::cli
