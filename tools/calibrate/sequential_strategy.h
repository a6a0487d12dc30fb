#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "stage_runner.h"

namespace repose::cli {

/// The sequential strategy (docs/SEQUENTIAL.md): an initial Latin hypercube with replicate fills
/// of the box's centre, then batches chosen by a Gaussian-process surrogate where they teach the
/// most about which settings give the target, until the setting nearest the target is within the
/// tolerance with the configured probability or the budget is spent; then the same verification
/// as the paper's workflow. Writes report.json's "sequential" and "verification". Returns the
/// verified point (every factor, actual units), or nothing when --plan stopped at a stage.
/// Throws std::runtime_error, the runs so far kept, when no setting in the box is consistent
/// with the target.
std::optional<std::vector<double>> runSequentialStrategy(const CalibrateConfig& config, StageRunner& runner,
                                                         nlohmann::json& report, std::size_t jobs);

}  // namespace repose::cli
