#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "stage_runner.h"

namespace repose::cli {

/// The paper's workflow (Wang et al. 2022 §4.3–§5; docs/CALIBRATE.md): Plackett–Burman screening,
/// steepest ascent, a response surface solved for the target, and verification, each stage's
/// section written into `report`. Returns the verified point (every factor, actual units), or
/// nothing when --plan stopped at a stage. Throws as runCalibration says.
std::optional<std::vector<double>> runPaperStrategy(const CalibrateConfig& config, StageRunner& runner,
                                                    nlohmann::json& report);

}  // namespace repose::cli
