#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "calibrate_progress.h"
#include "commands.h"
#include "interrupt.h"
#include "text_table.h"  // formatNumber, formatP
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

// A report number that JSON holds as null where it was NaN.
double numberOr(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// How each factor got its calibrated value.
std::string factorStatus(const json& report, const std::string& name) {
  const json significant = report.value(json::json_pointer("/screening/significant"), json::array());
  const bool isSignificant = std::find(significant.begin(), significant.end(), name) != significant.end();
  if (!isSignificant) return "held at its centre (not significant in screening)";
  if (report.value(json::json_pointer("/surface/skipped"), false)) return "given (verification/point; surface skipped)";
  return "calibrated";
}

// Left-aligned columns: the keys and the notes read as text, not as numbers.
void printCalibratedValues(const json& report) {
  std::vector<std::array<std::string, 4>> rows{{"factor", "key", "value", "how"}};
  for (const auto& f : report["factors"]) {
    const auto key = f["key"].get<std::string>(), name = f["name"].get<std::string>();
    rows.push_back({name, key, formatNumber(report["calibrated"][key].get<double>(), 6), factorStatus(report, name)});
  }
  std::array<std::size_t, 3> width{};
  for (const auto& row : rows)
    for (std::size_t i = 0; i < width.size(); ++i) width[i] = std::max(width[i], row[i].size());
  std::printf("calibrated values (response: %s angle):\n", report["response"].get<std::string>().c_str());
  for (const auto& row : rows)
    std::printf("  %-*s  %-*s  %-*s  %s\n", static_cast<int>(width[0]), row[0].c_str(), static_cast<int>(width[1]),
                row[1].c_str(), static_cast<int>(width[2]), row[2].c_str(), row[3].c_str());
}

void printVerification(const json& v) {
  if (!v.contains("mean_deg")) {
    std::printf("verification: skipped\n");
    return;
  }
  std::printf(
      "verification: %.2f ± %.2f deg over %zu runs, target %.2f deg (error %.2f %%), F %s p %s, Welch t %s p %s\n",
      v["mean_deg"].get<double>(), v["sd_deg"].get<double>(), v["values_deg"].size(), v["target_deg"].get<double>(),
      v["mean_relative_error_pct"].get<double>(), formatNumber(numberOr(v, "F"), 4).c_str(),
      formatP(numberOr(v, "p_F")).c_str(), formatNumber(numberOr(v, "t"), 4).c_str(),
      formatP(numberOr(v, "p_t")).c_str());
  const double error = v["mean_relative_error_pct"].get<double>(), tolerance = numberOr(v, "tolerance_pct");
  const std::string alpha = formatNumber(numberOr(v, "alpha"), 3);
  std::printf("verdict: mean %s the %s %% tolerance; F test: variances %s at alpha %s; Welch t test: means %s\n",
              error <= tolerance ? "within" : "outside", formatNumber(tolerance, 3).c_str(),
              v.value("variance_differs", false) ? "differ" : "do not differ", alpha.c_str(),
              v.value("mean_differs", false) ? "differ" : "do not differ");
}

void printSummary(const json& report, const std::string& workdir) {
  printCalibratedValues(report);
  printVerification(report["verification"]);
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
  // Slurm reports its runs only once the whole array has ended: a count, but no time left.
  const int slots = options.executor.kind == "local" ? options.executor.jobs : 0;
  CalibrationProgressPrinter printer(stderr, ::isatty(STDERR_FILENO) != 0, options.executor.kind, slots);
  CalibrationProgress progress;
  if (!o.json) {
    progress.stageStarted = [&](const std::string& stage, std::size_t pending, std::size_t total) {
      printer.stageStarted(stage, pending, total);
    };
    progress.stageDoneEarlier = [&](const std::string& stage, std::size_t total) {
      printer.stageDoneEarlier(stage, total);
    };
    progress.runEnded = [&](const std::string& stage, std::size_t, bool finished, double wallSeconds) {
      printer.runEnded(stage, finished, wallSeconds);
    };
  }
  progress.runFailed = [&](const std::string& stage, std::size_t index, const std::string& run,
                           const std::string& error) {
    printer.breakLine();
    std::fprintf(stderr, "repose: warning: %s run %zu (%s) failed: %s\n", stage.c_str(), index, run.c_str(),
                 error.c_str());
  };
  // SIGINT/SIGTERM (a terminal, `timeout`, a scheduler) stop the runs at a checkpoint and wait
  // for them; a rerun goes on from there. Installed even when started with SIGINT ignored.
  const InterruptGuard interrupts;
  const auto outcome = runCalibration(config, options, progress);
  printer.breakLine();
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
