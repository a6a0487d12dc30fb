#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_store.h"

namespace repose::cli {

/// How long one call of the calibration took, stage by stage, for report.json's `timing`
/// (docs/CALIBRATE.md "Report"). It counts only this call: the runs it executed and the wall
/// time it spent; runs found finished (by an earlier call, or shared with an earlier stage) are
/// counted apart, and a call that found any finished run is a resumed one.
class CalibrationTiming {
 public:
  /// Starts the clock; `store` tells which runs had finished before this call.
  explicit CalibrationTiming(const RunStore& store);

  /// A stage's runs (`hashes`), of which this call executed those at `executed`, in
  /// `wallSeconds`. The runs' CPU and wall seconds are read from their result.json (cpu_s, wall_s).
  void addStage(const std::string& stage, const std::vector<std::string>& hashes, const std::vector<int>& executed,
                double wallSeconds);

  /// {"started_utc", "resumed", "finished_before" (runs finished before this call), "wall_s" (so
  /// far), "cpu_s" and "run_wall_s" (summed over the runs executed), "stages": [{"stage", "runs",
  /// "executed", "found_finished", "wall_s", "cpu_s", "run_wall_s"}]}. A run without cpu_s
  /// (written by an older version) adds nothing and is counted in "runs_without_cpu_s".
  nlohmann::json toJson() const;

 private:
  const RunStore& store_;
  std::chrono::steady_clock::time_point start_;
  std::string startedUtc_;
  std::size_t finishedBefore_ = 0;
  nlohmann::json stages_ = nlohmann::json::array();
};

/// The seconds since `since`.
double secondsSince(std::chrono::steady_clock::time_point since);

/// A time as "2026-12-22T10:49:59Z".
std::string utcTimestamp(std::chrono::system_clock::time_point t);

}  // namespace repose::cli
