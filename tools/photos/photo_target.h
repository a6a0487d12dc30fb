#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "measure_report.h"

namespace repose::cli {

/// Measures the photos of a calibration target with the `repose measure` pipeline (default
/// options, as `repose measure PHOTOS` without flags). Each pattern is a photo file, a directory
/// of photos (its image files, sorted by name) or a glob (`photos/*.jpg`), relative to `baseDir`.
/// Every photo must measure: the first that does not is a one-line error
/// "<where>: <photo>: <reason>" (with how many others failed). Returns the photos in order.
std::vector<PhotoResult> measureTargetPhotos(const std::vector<std::string>& patterns,
                                             const std::filesystem::path& baseDir, const std::string& where);

}  // namespace repose::cli
