#include "workflow.h"

#include <algorithm>
#include <stdexcept>

#include "atomic_file.h"
#include "calibration_json.h"
#include "calibration_report.h"
#include "paper_strategy.h"
#include "sequential_strategy.h"
#include "stage_runner.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json factorsJson(const CalibrateConfig& c) {
  json a = json::array();
  for (const auto& f : c.factors)
    a.push_back({{"name", f.factor.name}, {"key", f.key}, {"low", f.factor.low}, {"high", f.factor.high}});
  return a;
}

}  // namespace

CalibrationOutcome runCalibration(const CalibrateConfig& c, const CalibrationOptions& options,
                                  const CalibrationProgress& progress) {
  fs::create_directories(options.workdir);
  json report{{"config", c.json},
              {"target", targetJson(c.target)},
              {"response", c.response},
              {"factors", factorsJson(c)},
              {"failed_runs", json::array()}};
  report["target"]["note"] = c.json["target"]["note"];
  if (!c.targetPhotos.empty()) report["target"]["photos"] = measureReportJson(c.targetPhotos, std::nullopt);
  StageRunner runner(c, options, progress, report);
  report["workdir"] = runner.store().workdir().string();
  report["strategy"] = c.strategy;
  const auto verified =
      c.strategy == "sequential"
          ? runSequentialStrategy(c, runner, report, static_cast<std::size_t>(std::max(options.executor.jobs, 1)))
          : runPaperStrategy(c, runner, report);
  if (!verified) return {runner.planned(), {}};
  const json calibrated = pointConfig(c, *verified, c.baseSeed);
  writeFileAtomically(runner.store().workdir() / "calibrated.json", calibrated.dump(2) + "\n");
  report["calibrated_config"] = "calibrated.json";
  report["calibrated"] = json::object();
  for (std::size_t i = 0; i < c.factors.size(); ++i) report["calibrated"][c.factors[i].key] = (*verified)[i];
  report["timing"] = runner.timing().toJson();
  writeReport(runner.store().workdir(), report);
  return {std::nullopt, report};
}

}  // namespace repose::cli
