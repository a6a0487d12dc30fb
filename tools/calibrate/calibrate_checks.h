#pragma once

#include <filesystem>

#include "calibrate_config.h"

namespace repose::cli {

/// Reads the stages', the solve's and the executor's settings of a loaded calibrate config into
/// its typed fields, checking the config whole, so that a value that could only fail hours later,
/// at its stage or in its runs, is refused before the first run (and by --plan): every
/// stage's enums, counts and ranges; the factors (identifier names, no duplicates, no whole-
/// number keys) and every point the designs can reach, through the heap config's own checks
/// (each factor's low and high, the box's corners, the surface ranges and the verification
/// point); the executor. Errors name the file and the key by JSON pointer.
void readCalibrateSettings(CalibrateConfig& config, const std::filesystem::path& file);

/// True for a factor name: a letter, then letters, digits or underscores. Factor names become
/// model terms, table headings and plot labels, never code.
bool isFactorName(const std::string& name);

}  // namespace repose::cli
