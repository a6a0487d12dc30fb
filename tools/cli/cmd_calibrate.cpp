#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "commands.h"
#include "interrupt.h"
#include "workflow.h"

namespace repose::cli {

using nlohmann::json;

namespace {

struct CalibrateOptions {
  std::string config;
  std::string workdir;
  int jobs = 0;           // 0 = the config's
  int threadsPerRun = 0;  // 0 = the config's
  std::string executor;   // empty = the config's
  bool plan = false;
  bool json = false;
};

// The config's executor with the command line's overrides.
ExecutorOptions executorOptions(const CalibrateConfig& config, const CalibrateOptions& o) {
  ExecutorOptions e = config.executor;
  if (!o.executor.empty()) e.kind = o.executor;
  if (o.jobs > 0) e.jobs = o.jobs;
  if (o.threadsPerRun > 0) e.threadsPerRun = o.threadsPerRun;
  return e;
}

void printSummary(const json& report, const std::string& workdir) {
  const auto& v = report["verification"];
  if (v.contains("mean_deg"))
    std::printf(
        "verification: %.2f ± %.2f deg over %zu runs, target %.2f deg (error %.2f %%), F %.4g p %.4g, "
        "Welch t %.4g p %.4g\n",
        v["mean_deg"].get<double>(), v["sd_deg"].get<double>(), v["values_deg"].size(), v["target_deg"].get<double>(),
        v["mean_relative_error_pct"].get<double>(), v["F"].get<double>(), v["p_F"].get<double>(), v["t"].get<double>(),
        v["p_t"].get<double>());
  std::printf("report: %s/report.html, calibrated config: %s/calibrated.json\n", workdir.c_str(), workdir.c_str());
}

void printPlan(const PlannedStage& p, bool asJson) {
  if (asJson)
    std::cout << json{{"manifest", p.manifest.string()}, {"pending", p.pending}}.dump(2) << '\n';
  else
    std::printf(
        "next stage: %zu run(s) to do, manifest %s\n(run them with `repose run-point %s INDEX`, then "
        "rerun this command)\n",
        p.pending, p.manifest.c_str(), p.manifest.c_str());
}

void runCalibrate(const CalibrateOptions& o) {
  const auto config = loadCalibrateConfig(o.config);
  const CalibrationOptions options{o.workdir, executorOptions(config, o), o.plan};
  CalibrationProgress progress;
  if (!o.json)
    progress.stageStarted = [&](const std::string& stage, std::size_t pending, std::size_t total) {
      std::fprintf(stderr, "%s: %zu of %zu runs to do (%s, %d at a time)\n", stage.c_str(), pending, total,
                   options.executor.kind.c_str(), options.executor.jobs);
    };
  progress.runFailed = [](const std::string& stage, std::size_t index, const std::string& run,
                          const std::string& error) {
    std::fprintf(stderr, "repose: warning: %s run %zu (%s) failed: %s\n", stage.c_str(), index, run.c_str(),
                 error.c_str());
  };
  // SIGINT/SIGTERM (a terminal, `timeout`, a scheduler) stop the runs at a checkpoint and wait
  // for them; a rerun goes on from there. Installed even when started with SIGINT ignored.
  const InterruptGuard interrupts;
  const auto outcome = runCalibration(config, options, progress);
  if (outcome.planned)
    printPlan(*outcome.planned, o.json);
  else if (o.json)
    std::cout << outcome.report.dump(2) << '\n';
  else
    printSummary(outcome.report, o.workdir);
}

}  // namespace

void addCalibrateCommand(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* sub = app.add_subcommand(
      "calibrate", "Calibrate friction parameters against a repose angle: screening, ascent, surface, verification");
  sub->add_option("config", o->config, "calibrate config (JSON; docs/CALIBRATE.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--workdir", o->workdir, "folder of the runs, manifests and report (reused: finished runs are kept)")
      ->required();
  sub->add_option("--jobs", o->jobs, "runs at a time (local executor; default: the config's)")
      ->check(CLI::Range(1, 4096));
  sub->add_option("--threads-per-run", o->threadsPerRun, "OpenMP threads per run (default: the config's)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--executor", o->executor, "local or slurm (default: the config's)")
      ->check(CLI::IsMember({"local", "slurm"}));
  sub->add_flag("--plan", o->plan, "write the manifest of the next stage's runs and stop");
  sub->add_flag("--json", o->json, "print report.json");
  sub->callback([o] { runCalibrate(*o); });
}

}  // namespace repose::cli
