#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate_settings.h"
#include "calibration_stages.h"
#include "executor.h"
#include "measure_report.h"
#include "repose/doe/coding.h"

namespace repose::cli {

/// One calibrated parameter: a factor of the designs and the heap-config key it sets.
struct CalibrationFactor {
  doe::Factor factor;  ///< name (A, B, ...) and the screening box [low, high] in actual units
  std::string key;     ///< JSON pointer into the heap config, e.g. "/seed_seed/static_friction"
};

/// A `repose calibrate` config (docs/CALIBRATE.md), after defaults and checks.
struct CalibrateConfig {
  nlohmann::json simulation;  ///< the full heap config every run starts from (defaults applied)
  TargetSample target;
  std::vector<PhotoResult> targetPhotos;  ///< the photos measured for the target, when it came from photos
  std::string response;                   ///< "geometric" (result.json geometric/mean_deg) or "image"
  std::vector<CalibrationFactor> factors;
  std::string seedKey;             ///< JSON pointer of the run's random seed
  unsigned baseSeed = 1;           ///< the design runs' first common seed (common random numbers)
  std::string strategy = "paper";  ///< "paper" (Wang et al.'s stages) or "sequential"
  SequentialSettings sequential;
  ScreeningSettings screening;
  AscentSettings ascent;
  SurfaceSettings surface;
  SolveSettings solve;
  VerificationSettings verification;
  ExecutorOptions executor;   ///< as the config gives it; the command line may override it
  bool stopOnFailure = true;  ///< "on_failure": "stop" | "continue"
  nlohmann::json json;        ///< the whole config after defaults, for the report

  std::vector<doe::Factor> designFactors() const;  ///< each factor's name and screening box, in order
  std::vector<double> centres() const;             ///< each factor at the centre of its box
  std::optional<std::size_t> factorIndex(const std::string& name) const;  ///< the factor of that name
};

/// Reads and checks a calibrate config; errors name the file and the key by JSON pointer.
CalibrateConfig loadCalibrateConfig(const std::filesystem::path& file);

/// The heap config of one run: the base simulation with the factors' values and the seed set.
nlohmann::json pointConfig(const CalibrateConfig& config, const std::vector<double>& factorValues, unsigned seed);

}  // namespace repose::cli
