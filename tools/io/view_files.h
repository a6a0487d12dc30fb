#pragma once

#include <filesystem>
#include <string>

namespace repose::cli {

/// An azimuth as it appears in file names: "0", "45", "22.5", "-30".
std::string azimuthLabel(double azimuthDeg);

/// The image file of one view: `output` itself for a single view; for several, the azimuth
/// joined to the stem (heap.png → heap_0.png, heap_45.png, ...). `suffix` is appended to the
/// stem after it ("_overlay" → heap_45_overlay.png, or heap_overlay.png for a single view).
std::filesystem::path viewImagePath(const std::filesystem::path& output, double azimuthDeg, bool severalViews,
                                    const std::string& suffix = "");

}  // namespace repose::cli
