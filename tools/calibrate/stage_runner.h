#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "calibration_stages.h"
#include "calibration_timing.h"
#include "run_store.h"
#include "workflow.h"

// What every calibration strategy does with its runs (docs/CALIBRATE.md): store them by hash,
// execute the ones not finished, read back their response, record failures and timing, and run
// the verification's repeats. A strategy decides only which points each stage runs.
namespace repose::cli {

/// A finished run: the response the calibration uses, and both its angles.
struct FinishedRun {
  double response = 0;
  RunAngles angles;
};

/// A stage's runs (nothing for a failed run when the config says to go on), or nothing at all
/// when --plan stopped at the stage.
using StageRuns = std::optional<std::vector<std::optional<FinishedRun>>>;

class StageRunner {
 public:
  /// `report` is report.json as it is built; failed runs go to its "failed_runs".
  StageRunner(const CalibrateConfig& config, const CalibrationOptions& options, const CalibrationProgress& progress,
              nlohmann::json& report);

  /// Runs (or finds finished) the points (full heap configs) of one stage. `hashesOut`, if given,
  /// receives the runs' hashes in order. Throws as runCalibration says.
  StageRuns runStage(const std::string& stage, const std::vector<nlohmann::json>& points,
                     std::vector<std::string>* hashesOut = nullptr);

  /// Runs a design stage: every row of `design` (all factors, actual units) with each of
  /// `replicates` fills (seeds base_seed, base_seed + 1, …). `coords` are the rows in the
  /// coordinates the stage's model uses (the design's own factors).
  std::optional<DesignRuns> runDesign(const std::string& stage, unsigned replicates, const doe::Matrix& design,
                                      const doe::Matrix& coords);

  /// One verification round (Tables 14–16) at `point` (all factors): its repeats with their own
  /// seeds, report.json's "verification" for it, and its line appended to `roundsJson`.
  /// `predictedDeg` is the strategy's prediction there (NaN without one). Returns the round's
  /// statistics, or nothing under --plan.
  struct Round {
    Verification statistics;
    std::vector<double> values;  ///< the repeats' responses
  };
  std::optional<Round> verificationRound(int round, const std::vector<double>& point, double predictedDeg,
                                         bool beyondBox, nlohmann::json& roundsJson);

  /// Set once a stage stopped --plan: its manifest and pending runs.
  const std::optional<PlannedStage>& planned() const { return planned_; }
  RunStore& store() { return store_; }
  const CalibrationTiming& timing() const { return timing_; }

 private:
  std::optional<FinishedRun> finished(const nlohmann::json& result, std::string& error) const;
  void execute(const std::string& stage, const std::filesystem::path& manifest, const std::vector<int>& pending,
               const std::vector<std::string>& hashes);

  const CalibrateConfig& c_;
  const CalibrationOptions& o_;
  const CalibrationProgress& progress_;
  nlohmann::json& report_;
  RunStore store_;
  CalibrationTiming timing_{store_};  // after store_, which it reads
  std::optional<PlannedStage> planned_;
};

}  // namespace repose::cli
