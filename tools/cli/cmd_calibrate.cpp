#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "calibrate_config.h"
#include "calibration_json.h"
#include "calibration_report.h"
#include "calibration_stages.h"
#include "commands.h"
#include "doe_json.h"
#include "executor.h"
#include "interrupt.h"
#include "run_store.h"

namespace repose::cli {

namespace fs = std::filesystem;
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

// Thrown by --plan once the next stage's manifest is written.
struct PlanWritten {
  fs::path manifest;
  std::size_t pending;
};

class Calibration {
 public:
  Calibration(const CalibrateConfig& c, const CalibrateOptions& o) : c_(c), o_(o), store_(o.workdir) {
    const json& e = c.executor;
    exec_.kind = o.executor.empty() ? e["kind"].get<std::string>() : o.executor;
    exec_.jobs = o.jobs > 0 ? o.jobs : e["jobs"].get<int>();
    exec_.threadsPerRun = o.threadsPerRun > 0 ? o.threadsPerRun : e["threads_per_run"].get<int>();
    exec_.slurmPartition = e["slurm_partition"];
  }

  json run() {
    report_ = {{"config", c_.json},
               {"workdir", store_.workdir().string()},
               {"target", targetJson(c_.target)},
               {"response", c_.response},
               {"factors", factorsJson()},
               {"failed_runs", json::array()}};
    report_["target"]["note"] = c_.json["target"]["note"];
    if (!c_.targetPhotos.empty()) report_["target"]["photos"] = measureReportJson(c_.targetPhotos, std::nullopt);
    const auto significant = screening();
    const auto surfaceBox = ascent(significant);
    const auto chosen = surface(significant, surfaceBox);
    const auto verified = verification(chosen);
    const json calibrated = pointConfig(c_, verified, c_.baseSeed);
    writeFileAtomically(store_.workdir() / "calibrated.json", calibrated.dump(2) + "\n");
    report_["calibrated_config"] = "calibrated.json";
    report_["calibrated"] = json::object();
    for (std::size_t i = 0; i < c_.factors.size(); ++i) report_["calibrated"][c_.factors[i].key] = verified[i];
    writeReport(store_.workdir(), report_);
    return report_;
  }

 private:
  // The response of a finished run: its geometric or its image angle (docs/CALIBRATE.md
  // "response"); a run without the image angle it should have is an error saying why.
  std::optional<double> response(const json& result, std::string& error) const {
    if (c_.response == "geometric") return result.at("geometric").at("mean_deg").get<double>();
    if (result.contains("image") && result["image"].contains("mean_deg"))
      return result["image"]["mean_deg"].get<double>();
    error = "no image angle in result.json (" +
            (result.contains("image") ? "rendering failed: " + result["image"].value("error", std::string("?"))
                                      : std::string("the run was not rendered")) +
            ")";
    return std::nullopt;
  }

  // Runs (or finds finished) the points of one stage; returns each run's response (geometric or
  // image angle), or nothing for a failed run when the config says to go on. `hashesOut`, if
  // given, receives the runs' hashes in order.
  std::vector<std::optional<double>> runStage(const std::string& stage, const std::vector<json>& points,
                                              std::vector<std::string>* hashesOut = nullptr) {
    std::vector<std::string> hashes;
    for (const auto& p : points) hashes.push_back(store_.add(p));
    const fs::path manifest = store_.writeManifest(stage, hashes);
    std::vector<int> pending;
    for (std::size_t i = 0; i < hashes.size(); ++i)
      if (!store_.isDone(hashes[i])) pending.push_back(static_cast<int>(i));
    if (o_.plan && !pending.empty()) throw PlanWritten{manifest, pending.size()};
    if (!pending.empty()) {
      if (!o_.json)
        std::fprintf(stderr, "%s: %zu of %zu runs to do (%s, %d at a time)\n", stage.c_str(), pending.size(),
                     hashes.size(), exec_.kind.c_str(), exec_.jobs);
      executeRuns(manifest, pending, exec_);
      if (InterruptGuard::flag().load()) {
        std::size_t done = 0;
        for (const auto& h : hashes) done += store_.isDone(h) ? 1 : 0;
        throw std::runtime_error(std::string("interrupted by ") +
                                 (InterruptGuard::signal() == SIGTERM ? "SIGTERM" : "SIGINT") + " in stage " + stage +
                                 " (" + std::to_string(done) + " of " + std::to_string(hashes.size()) +
                                 " runs finished, the others kept at their last finished stage); rerun the same "
                                 "command to continue");
      }
    }
    std::vector<std::optional<double>> y;
    json failures = json::array();
    for (std::size_t i = 0; i < hashes.size(); ++i) {
      const auto r = store_.result(hashes[i]);
      std::string why;
      if (r) {
        if (const auto value = response(*r, why)) {
          y.push_back(value);
          continue;
        }
      } else {
        why = store_.failure(hashes[i]).value_or("did not finish (see " +
                                                 (store_.runDir(hashes[i]) / "log.txt").string() + ")");
      }
      failures.push_back({{"stage", stage}, {"index", i}, {"run", hashes[i]}, {"error", why}});
      y.push_back(std::nullopt);
    }
    for (const auto& f : failures) {
      report_["failed_runs"].push_back(f);
      std::fprintf(stderr, "repose: warning: %s run %zu (%s) failed: %s\n", stage.c_str(),
                   f["index"].get<std::size_t>(), f["run"].get<std::string>().c_str(),
                   f["error"].get<std::string>().c_str());
    }
    if (!failures.empty() && c_.stopOnFailure)
      throw std::runtime_error(std::to_string(failures.size()) + " run(s) of stage " + stage +
                               " failed (first: " + failures[0]["error"].get<std::string>() +
                               "); rerun to retry them, or set \"on_failure\": \"continue\"");
    if (hashesOut) *hashesOut = hashes;
    return y;
  }

  // Runs a design stage: every design point (all factors given) with each of the stage's
  // replicate fills (seeds base_seed, base_seed + 1, …).
  // `coords` are the points in the coordinates the stage's model uses (the design's own factors).
  DesignRuns runDesign(const std::string& stage, const doe::Matrix& design, const doe::Matrix& coords) {
    std::vector<json> points;
    std::vector<unsigned> seeds;
    const unsigned replicates = c_.json[stage]["replicates"].get<unsigned>();
    for (unsigned r = 0; r < replicates; ++r) seeds.push_back(c_.baseSeed + r);
    for (const auto& row : design)
      for (const unsigned seed : seeds) points.push_back(pointConfig(c_, row, seed));
    const auto y = runStage(stage, points);
    DesignRuns d;
    for (std::size_t i = 0; i < design.size(); ++i) {
      DesignPoint p{coords[i], {}, {}};
      for (std::size_t r = 0; r < seeds.size(); ++r)
        if (const auto& v = y[i * seeds.size() + r]) {
          p.values.push_back(*v);
          p.seeds.push_back(seeds[r]);
          d.runRows.push_back(coords[i]);
          d.runValues.push_back(*v);
        }
      d.indexOfPoint.push_back(p.values.empty() ? std::nullopt : std::optional<std::size_t>(d.points.size()));
      if (!p.values.empty()) d.points.push_back(std::move(p));
    }
    return d;
  }

  std::vector<doe::Factor> factors() const {
    std::vector<doe::Factor> f;
    for (const auto& cf : c_.factors) f.push_back(cf.factor);
    return f;
  }

  std::vector<double> centres() const {
    std::vector<double> v;
    for (const auto& cf : c_.factors) v.push_back(cf.factor.centre());
    return v;
  }

  std::size_t factorIndex(const std::string& name, const std::string& where) const {
    for (std::size_t i = 0; i < c_.factors.size(); ++i)
      if (c_.factors[i].factor.name == name) return i;
    throw std::runtime_error(where + ": no factor named '" + name + "'");
  }

  json factorsJson() const {
    json a = json::array();
    for (const auto& f : c_.factors)
      a.push_back({{"name", f.factor.name}, {"key", f.key}, {"low", f.factor.low}, {"high", f.factor.high}});
    return a;
  }

  std::vector<std::size_t> screening() {
    const json& s = c_.screening;
    std::vector<std::size_t> significant;
    // The stages' settings agree with each other: checked at load (calibrate_checks.cpp).
    if (s["skip"].get<bool>()) {
      for (const auto& n : s["significant"]) significant.push_back(factorIndex(n, "/screening/significant"));
      report_["screening"] = {{"skipped", true}, {"significant", s["significant"]}};
      return significant;
    }
    const auto design = screeningDesign(factors(), s["runs"].get<std::size_t>(), s["center_points"].get<std::size_t>());
    const auto runs = runDesign("screening", design, design);
    const auto a = analyzeScreening(factors(), runs.runRows, runs.runValues, s["alpha"].get<double>());
    json names = json::array();
    for (const auto i : a.significant) names.push_back(c_.factors[i].factor.name);
    report_["screening"] = {{"design", designJson(factors(), runs.points)},
                            {"analysis", analysisJson(a.analysis)},
                            {"alpha", s["alpha"]},
                            {"significant", names}};
    if (a.significant.empty())
      throw std::runtime_error("screening: no factor is significant at alpha " + s["alpha"].dump() +
                               " (see the report's ANOVA); widen the factor ranges or raise /screening/alpha");
    return a.significant;
  }

  // Returns the response-surface factors (the box of the next design).
  std::vector<doe::Factor> ascent(std::vector<std::size_t> significant) {
    const json& surf = c_.surface;
    if (surf["ranges"].is_object()) {
      std::vector<doe::Factor> box;
      for (const auto i : significant) {
        const auto& name = c_.factors[i].factor.name;
        const auto r = surf["ranges"][name].get<std::vector<double>>();
        box.push_back({name, r[0], r[1]});
      }
      report_["ascent"] = {{"skipped", true}};
      return box;
    }
    const auto path = ascentPath(factors(), significant, c_.ascent["steps"].get<std::size_t>());
    const auto runs = runDesign("ascent", path, path);
    std::vector<double> means;
    for (const auto& p : runs.points) means.push_back(p.mean());
    const auto choice = chooseAscentStep(means, c_.target.mean);
    std::size_t best = 0;  // the chosen point's index in the full path
    for (std::size_t i = 0; i < path.size(); ++i)
      if (runs.indexOfPoint[i] == choice.best) best = i;
    report_["ascent"] = {{"design", designJson(factors(), runs.points)},
                         {"relative_error_pct", choice.relativeErrorPct},
                         {"best_step", best + 1}};
    path_ = path;
    return surfaceFactors(factors(), significant, path, best);
  }

  std::vector<double> surface(const std::vector<std::size_t>& significant, const std::vector<doe::Factor>& box) {
    const json& s = c_.surface;
    std::vector<double> chosen = centres();
    if (s["skip"].get<bool>()) {
      const json& p = c_.verification["point"];
      for (auto it = p.begin(); it != p.end(); ++it) chosen[factorIndex(it.key(), "/verification/point")] = it.value();
      report_["surface"] = {{"skipped", true}};
      return chosen;
    }
    auto local = surfaceDesign(box, s["design"], s["center_points"].get<std::size_t>());
    doe::Matrix full;
    for (auto& row : local) {
      auto values = centres();
      for (std::size_t k = 0; k < significant.size(); ++k)
        values[significant[k]] = row[k] = onPath(significant[k], row[k]);
      full.push_back(values);
    }
    const auto runs = runDesign("surface", full, local);
    SolveRule rule;
    for (const auto& f : box)
      rule.closestTo.push_back(c_.solve["closest_to"].contains(f.name)
                                   ? std::optional<double>(c_.solve["closest_to"][f.name].get<double>())
                                   : std::nullopt);
    const auto a = analyzeSurface(box, runs.runRows, runs.runValues, c_.target.mean, rule);
    fit_ = SurfaceFit{a, box, significant, rule};
    for (std::size_t k = 0; k < significant.size(); ++k) chosen[significant[k]] = a.chosen[k];
    report_["surface"] = {{"design", designJson(box, runs.points)},
                          {"analysis", analysisJson(a.analysis)},
                          {"target_curve", a.curve},
                          {"chosen", a.chosen},
                          {"predicted_deg", a.predicted},
                          {"rule", c_.solve}};
    return chosen;
  }

  // Verification (Tables 14–16) at the chosen point. With "rounds" > 1 and a fitted surface, a
  // round whose mean misses the target by more than "tolerance_pct" moves the point: the surface's
  // level is taken as off by what the round measured (mean − prediction), and the surface is
  // solved again for the target minus that offset; the next round verifies there with new seeds.
  // Where the design's box cannot reach that target, the box widened by half its width on each
  // side (within the factors' ranges) is tried: a fit whose best point lies on the box's edge
  // would otherwise be stuck there, and the next round measures the extrapolated point.
  // The report's verification is the last round's. Returns the verified point.
  std::vector<double> verification(std::vector<double> point) {
    const json& v = c_.verification;
    if (v["skip"].get<bool>()) {
      report_["verification"] = {{"skipped", true}};
      return point;
    }
    const unsigned repeats = v["repeats"];
    const unsigned first = v["first_seed"];
    const int rounds = v["rounds"];
    const double alpha = v["alpha"], tolerance = v["tolerance_pct"];
    json roundsJson = json::array();
    bool beyondBox = false;  // the round's point lies outside the surface design's box
    for (int round = 0;; ++round) {
      std::vector<json> points;
      std::vector<unsigned> seeds;
      for (unsigned i = 0; i < repeats; ++i) {
        seeds.push_back(first + static_cast<unsigned>(round) * repeats + i);
        points.push_back(pointConfig(c_, point, seeds.back()));
        // A per-stage override: render the verification heaps (for the report) without rendering
        // every design run. It is part of the run's config, hence of its hash.
        if (v["render"].is_boolean()) points.back()["output"]["render"] = v["render"];
      }
      std::vector<std::string> hashes;
      const std::string stage = round == 0 ? "verification" : "verification-" + std::to_string(round + 1);
      const auto y = runStage(stage, points, &hashes);
      std::vector<double> values;
      std::vector<unsigned> kept;
      json heaps = json::array();
      for (std::size_t i = 0; i < y.size(); ++i) {
        if (!y[i]) continue;
        values.push_back(*y[i]);
        kept.push_back(seeds[i]);
        heaps.push_back(heapRunJson(seeds[i], hashes[i], *store_.result(hashes[i]), store_.workdir()));
      }
      const auto r = verify(values, c_.target, alpha);
      const double predicted =
          fit_ ? fit_->analysis.model.predict(surfacePart(point)) : std::numeric_limits<double>::quiet_NaN();
      roundsJson.push_back({{"round", round + 1},
                            {"point", point},
                            {"predicted_deg", jsonNumber(predicted)},
                            {"mean_deg", r.mean},
                            {"sd_deg", r.sd},
                            {"n", values.size()},
                            {"mean_relative_error_pct", r.meanRelativeErrorPct},
                            {"beyond_surface_box", beyondBox}});
      report_["verification"] = verificationJson(r, values, kept, c_.target, alpha);
      report_["verification"]["rendered"] = points.front()["output"]["render"];
      report_["verification"]["runs"] = heaps;
      if (round + 1 >= rounds || r.meanRelativeErrorPct <= tolerance || !fit_) break;
      SurfaceAnalysis moved = fit_->analysis;
      std::vector<doe::Factor> limits;
      for (const auto i : fit_->significant) limits.push_back(c_.factors[i].factor);
      try {
        beyondBox = solveForRound(moved, fit_->box, limits, c_.target.mean - (r.mean - predicted), fit_->rule);
      } catch (const std::exception& e) {
        roundsJson.back()["not_moved"] = e.what();
        break;
      }
      for (std::size_t k = 0; k < fit_->significant.size(); ++k) point[fit_->significant[k]] = moved.chosen[k];
    }
    report_["verification"]["rounds"] = roundsJson;
    report_["verification"]["tolerance_pct"] = tolerance;
    return point;
  }

  // A surface level that is an ascent step up to rounding (centre ± step) takes the step's exact
  // value, so that the run's config, hence its hash, is the ascent's and it is not run twice.
  double onPath(std::size_t factor, double value) const {
    for (const auto& step : path_)
      if (std::abs(step[factor] - value) <= 1e-9 * std::max(1.0, std::abs(value))) return step[factor];
    return value;
  }

  // The surface factors' values of a full point.
  std::vector<double> surfacePart(const std::vector<double>& point) const {
    std::vector<double> x;
    for (const auto i : fit_->significant) x.push_back(point[i]);
    return x;
  }

  // The fitted response surface and how it was solved, for the verification's rounds.
  struct SurfaceFit {
    SurfaceAnalysis analysis;
    std::vector<doe::Factor> box;
    std::vector<std::size_t> significant;
    SolveRule rule;
  };
  std::optional<SurfaceFit> fit_;
  doe::Matrix path_;  // the steepest-ascent path, when it ran

  const CalibrateConfig& c_;
  const CalibrateOptions& o_;
  RunStore store_;
  ExecutorOptions exec_;
  json report_;
};

void runCalibrate(const CalibrateOptions& o) {
  const auto config = loadCalibrateConfig(o.config);
  fs::create_directories(o.workdir);
  // SIGINT/SIGTERM (a terminal, `timeout`, a scheduler) stop the runs at a checkpoint and wait
  // for them; a rerun goes on from there. Installed even when started with SIGINT ignored.
  const InterruptGuard interrupts;
  Calibration calibration(config, o);
  try {
    const json report = calibration.run();
    if (o.json) {
      std::cout << report.dump(2) << '\n';
      return;
    }
    const auto& v = report["verification"];
    if (v.contains("mean_deg"))
      std::printf(
          "verification: %.2f ± %.2f deg over %zu runs, target %.2f deg (error %.2f %%), F %.4g p %.4g, "
          "Welch t %.4g p %.4g\n",
          v["mean_deg"].get<double>(), v["sd_deg"].get<double>(), v["values_deg"].size(), v["target_deg"].get<double>(),
          v["mean_relative_error_pct"].get<double>(), v["F"].get<double>(), v["p_F"].get<double>(),
          v["t"].get<double>(), v["p_t"].get<double>());
    std::printf("report: %s/report.html, calibrated config: %s/calibrated.json\n", o.workdir.c_str(),
                o.workdir.c_str());
  } catch (const PlanWritten& p) {
    if (o.json)
      std::cout << json{{"manifest", p.manifest.string()}, {"pending", p.pending}}.dump(2) << '\n';
    else
      std::printf(
          "next stage: %zu run(s) to do, manifest %s\n(run them with `repose run-point %s INDEX`, then "
          "rerun this command)\n",
          p.pending, p.manifest.c_str(), p.manifest.c_str());
  }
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
