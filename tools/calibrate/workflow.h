#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "executor.h"

// The calibration workflow (docs/CALIBRATE.md): screening, steepest ascent, response surface,
// solve and verification, each stage's runs stored and reused by the run store, so that the same
// call on the same workdir goes on where an earlier one stopped.
namespace repose::cli {

struct CalibrationOptions {
  std::filesystem::path workdir;  ///< the runs, manifests, report and calibrated config
  ExecutorOptions executor;       ///< where the runs go
  bool plan = false;              ///< stop at the first stage with runs to do, once its manifest is written
};

/// What the workflow says while it runs; an unset callback is not called.
struct CalibrationProgress {
  /// A stage has `pending` of its `total` runs to do, about to be executed.
  std::function<void(const std::string& stage, std::size_t pending, std::size_t total)> stageStarted;
  /// Every one of a stage's `total` runs had finished before this call: nothing to execute.
  std::function<void(const std::string& stage, std::size_t total)> stageDoneEarlier;
  /// A run of the stage that started ended, as the executor saw it: its index in the stage,
  /// whether it finished, and its wall time in seconds (NaN where the executor cannot tell).
  std::function<void(const std::string& stage, std::size_t index, bool finished, double wallSeconds)> runEnded;
  /// A run of a stage failed (the calibration goes on without it when the config says so).
  std::function<void(const std::string& stage, std::size_t index, const std::string& run, const std::string& error)>
      runFailed;
};

/// The stage that `plan` stopped at: its manifest, for `repose run-point MANIFEST INDEX`.
struct PlannedStage {
  std::filesystem::path manifest;
  std::size_t pending = 0;  ///< runs still to do
};

struct CalibrationOutcome {
  std::optional<PlannedStage> planned;  ///< set when `plan` stopped before the end
  nlohmann::json report;                ///< report.json (also written to the workdir), when finished
};

/// Runs the calibration to its end (writing calibrated.json and the report into the workdir), or,
/// with `plan`, up to the first stage with runs to do. Throws std::runtime_error when a stage
/// cannot go on (no significant factor, a target out of reach, failed runs with "on_failure":
/// "stop") and when an InterruptGuard's signal stopped the runs, saying how to continue.
CalibrationOutcome runCalibration(const CalibrateConfig& config, const CalibrationOptions& options,
                                  const CalibrationProgress& progress = {});

}  // namespace repose::cli
