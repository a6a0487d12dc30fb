#include "workflow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <limits>
#include <stdexcept>

#include "atomic_file.h"
#include "calibration_json.h"
#include "calibration_report.h"
#include "calibration_stages.h"
#include "calibration_timing.h"
#include "calibration_uncertainty.h"
#include "doe_json.h"
#include "interrupt.h"
#include "run_store.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A finished run: the response the calibration uses, and both its angles.
struct FinishedRun {
  double response = 0;
  RunAngles angles;
};

// A stage's runs (nothing for a failed run when the config says to go on), or nothing at all when
// --plan stopped at the stage.
using StageRuns = std::optional<std::vector<std::optional<FinishedRun>>>;

class Calibration {
 public:
  Calibration(const CalibrateConfig& c, const CalibrationOptions& o, const CalibrationProgress& progress)
      : c_(c), o_(o), progress_(progress), store_(o.workdir) {}

  CalibrationOutcome run() {
    report_ = {{"config", c_.json},
               {"workdir", store_.workdir().string()},
               {"target", targetJson(c_.target)},
               {"response", c_.response},
               {"factors", factorsJson()},
               {"failed_runs", json::array()}};
    report_["target"]["note"] = c_.json["target"]["note"];
    if (!c_.targetPhotos.empty()) report_["target"]["photos"] = measureReportJson(c_.targetPhotos, std::nullopt);
    const auto significant = screening();
    if (!significant) return {planned_, {}};
    const auto surfaceBox = ascent(*significant);
    if (!surfaceBox) return {planned_, {}};
    const auto chosen = surface(*significant, *surfaceBox);
    if (!chosen) return {planned_, {}};
    const auto verified = verification(*chosen);
    if (!verified) return {planned_, {}};
    const json calibrated = pointConfig(c_, *verified, c_.baseSeed);
    writeFileAtomically(store_.workdir() / "calibrated.json", calibrated.dump(2) + "\n");
    report_["calibrated_config"] = "calibrated.json";
    report_["calibrated"] = json::object();
    for (std::size_t i = 0; i < c_.factors.size(); ++i) report_["calibrated"][c_.factors[i].key] = (*verified)[i];
    report_["timing"] = timing_.toJson();
    writeReport(store_.workdir(), report_);
    return {std::nullopt, report_};
  }

 private:
  // The response of a finished run: its geometric or its image angle (docs/CALIBRATE.md
  // "response"); a run without the image angle it should have is an error saying why.
  std::optional<FinishedRun> finished(const json& result, std::string& error) const {
    const RunAngles angles = runAngles(result);
    if (c_.response == "geometric") return FinishedRun{angles.geometricDeg, angles};
    if (angles.imageDeg) return FinishedRun{*angles.imageDeg, angles};
    error = "no image angle in result.json (" +
            (result.contains("image") ? "rendering failed: " + result["image"].value("error", std::string("?"))
                                      : std::string("the run was not rendered")) +
            ")";
    return std::nullopt;
  }

  // Runs (or finds finished) the points of one stage. `hashesOut`, if given, receives the runs'
  // hashes in order.
  StageRuns runStage(const std::string& stage, const std::vector<json>& points,
                     std::vector<std::string>* hashesOut = nullptr) {
    std::vector<std::string> hashes;
    for (const auto& p : points) hashes.push_back(store_.add(p));
    const fs::path manifest = store_.writeManifest(stage, hashes);
    std::vector<int> pending;
    for (std::size_t i = 0; i < hashes.size(); ++i)
      if (!store_.isDone(hashes[i])) pending.push_back(static_cast<int>(i));
    if (o_.plan && !pending.empty()) {
      planned_ = PlannedStage{manifest, pending.size()};
      return std::nullopt;
    }
    const auto stageStart = std::chrono::steady_clock::now();
    if (!pending.empty())
      execute(stage, manifest, pending, hashes);
    else if (progress_.stageDoneEarlier)
      progress_.stageDoneEarlier(stage, hashes.size());
    timing_.addStage(stage, hashes, pending, secondsSince(stageStart));
    std::vector<std::optional<FinishedRun>> y;
    json failures = json::array();
    for (std::size_t i = 0; i < hashes.size(); ++i) {
      std::string why;
      if (const auto r = store_.result(hashes[i])) {
        if (const auto value = finished(*r, why)) {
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
      if (progress_.runFailed)
        progress_.runFailed(stage, f["index"].get<std::size_t>(), f["run"].get<std::string>(),
                            f["error"].get<std::string>());
    }
    if (!failures.empty() && c_.stopOnFailure)
      throw std::runtime_error(std::to_string(failures.size()) + " run(s) of stage " + stage +
                               " failed (first: " + failures[0]["error"].get<std::string>() +
                               "); rerun to retry them, or set \"on_failure\": \"continue\"");
    if (hashesOut) *hashesOut = hashes;
    return y;
  }

  // Executes a stage's pending runs; an interrupt that stopped them ends the calibration.
  void execute(const std::string& stage, const fs::path& manifest, const std::vector<int>& pending,
               const std::vector<std::string>& hashes) {
    if (progress_.stageStarted) progress_.stageStarted(stage, pending.size(), hashes.size());
    ExecutorOptions executor = o_.executor;
    if (progress_.runEnded)
      executor.runEnded = [&](int index, bool finished, double wallSeconds) {
        progress_.runEnded(stage, static_cast<std::size_t>(index), finished, wallSeconds);
      };
    executeRuns(manifest, pending, executor);
    if (!InterruptGuard::flag().load()) return;
    std::size_t done = 0;
    for (const auto& h : hashes) done += store_.isDone(h) ? 1 : 0;
    throw std::runtime_error(std::string("interrupted by ") +
                             (InterruptGuard::signal() == SIGTERM ? "SIGTERM" : "SIGINT") + " in stage " + stage +
                             " (" + std::to_string(done) + " of " + std::to_string(hashes.size()) +
                             " runs finished, the others kept at their last finished stage); rerun the same "
                             "command to continue");
  }

  // Runs a design stage: every design point (all factors given) with each of the stage's
  // replicate fills (seeds base_seed, base_seed + 1, …).
  // `coords` are the points in the coordinates the stage's model uses (the design's own factors).
  std::optional<DesignRuns> runDesign(const std::string& stage, unsigned replicates, const doe::Matrix& design,
                                      const doe::Matrix& coords) {
    std::vector<json> points;
    std::vector<unsigned> seeds;
    for (unsigned r = 0; r < replicates; ++r) seeds.push_back(c_.baseSeed + r);
    for (const auto& row : design)
      for (const unsigned seed : seeds) points.push_back(pointConfig(c_, row, seed));
    const auto y = runStage(stage, points);
    if (!y) return std::nullopt;
    DesignRuns d;
    for (std::size_t i = 0; i < design.size(); ++i) {
      DesignPoint p{coords[i], {}, {}, {}};
      for (std::size_t r = 0; r < seeds.size(); ++r)
        if (const auto& run = (*y)[i * seeds.size() + r]) {
          p.values.push_back(run->response);
          p.seeds.push_back(seeds[r]);
          p.angles.push_back(run->angles);
          d.runRows.push_back(coords[i]);
          d.runValues.push_back(run->response);
        }
      d.indexOfPoint.push_back(p.values.empty() ? std::nullopt : std::optional<std::size_t>(d.points.size()));
      if (!p.values.empty()) d.points.push_back(std::move(p));
    }
    return d;
  }

  // Factor names were checked at load (calibrate_checks.cpp).
  std::size_t factorIndex(const std::string& name) const {
    if (const auto i = c_.factorIndex(name)) return *i;
    throw std::logic_error("no factor named '" + name + "'");
  }

  json factorsJson() const {
    json a = json::array();
    for (const auto& f : c_.factors)
      a.push_back({{"name", f.factor.name}, {"key", f.key}, {"low", f.factor.low}, {"high", f.factor.high}});
    return a;
  }

  json namesOf(const std::vector<std::size_t>& indices) const {
    json names = json::array();
    for (const auto i : indices) names.push_back(c_.factors[i].factor.name);
    return names;
  }

  std::optional<std::vector<std::size_t>> screening() {
    const auto& s = c_.screening;
    if (s.skip) {
      report_["screening"] = {{"skipped", true}, {"significant", namesOf(s.significant)}};
      return s.significant;
    }
    const auto design = screeningDesign(c_.designFactors(), s.runs, s.centrePoints);
    const auto runs = runDesign("screening", s.replicates, design, design);
    if (!runs) return std::nullopt;
    const auto a = analyzeScreening(c_.designFactors(), runs->runRows, runs->runValues, s.alpha);
    report_["screening"] = {{"design", designJson(c_.designFactors(), runs->points, c_.response)},
                            {"analysis", analysisJson(a.analysis)},
                            {"alpha", s.alpha},
                            {"significant", namesOf(a.significant)},
                            {"residuals", residualsJson(a.analysis)}};
    if (a.significant.empty())
      throw std::runtime_error("screening: no factor is significant at alpha " + json(s.alpha).dump() +
                               " (see the report's ANOVA); widen the factor ranges or raise /screening/alpha");
    return a.significant;
  }

  // Returns the response-surface factors (the box of the next design).
  std::optional<std::vector<doe::Factor>> ascent(const std::vector<std::size_t>& significant) {
    if (const auto& ranges = c_.surface.ranges) {
      std::vector<doe::Factor> box;
      for (const auto i : significant) {
        const auto& name = c_.factors[i].factor.name;
        box.push_back({name, ranges->at(name)[0], ranges->at(name)[1]});
      }
      report_["ascent"] = {{"skipped", true}};
      return box;
    }
    const auto path = ascentPath(c_.designFactors(), significant, c_.ascent.steps);
    const auto runs = runDesign("ascent", c_.ascent.replicates, path, path);
    if (!runs) return std::nullopt;
    std::vector<double> means;
    for (const auto& p : runs->points) means.push_back(p.mean());
    const auto choice = chooseAscentStep(means, c_.target.mean);
    std::size_t best = 0;  // the chosen point's index in the full path
    for (std::size_t i = 0; i < path.size(); ++i)
      if (runs->indexOfPoint[i] == choice.best) best = i;
    report_["ascent"] = {{"design", designJson(c_.designFactors(), runs->points, c_.response)},
                         {"relative_error_pct", choice.relativeErrorPct},
                         {"best_step", best + 1}};
    path_ = path;
    return surfaceFactors(c_.designFactors(), significant, path, best);
  }

  std::optional<std::vector<double>> surface(const std::vector<std::size_t>& significant,
                                             const std::vector<doe::Factor>& box) {
    const auto& s = c_.surface;
    std::vector<double> chosen = c_.centres();
    if (s.skip) {
      for (const auto& [name, value] : c_.verification.point) chosen[factorIndex(name)] = value;
      report_["surface"] = {{"skipped", true}};
      return chosen;
    }
    auto local = surfaceDesign(box, s.design, s.centrePoints);
    doe::Matrix full;
    for (auto& row : local) {
      auto values = c_.centres();
      for (std::size_t k = 0; k < significant.size(); ++k)
        values[significant[k]] = row[k] = onPath(significant[k], row[k]);
      full.push_back(values);
    }
    const auto runs = runDesign("surface", s.replicates, full, local);
    if (!runs) return std::nullopt;
    SolveRule rule;
    for (const auto& f : box) {
      const auto it = c_.solve.closestTo.find(f.name);
      rule.closestTo.push_back(it == c_.solve.closestTo.end() ? std::nullopt : std::optional<double>(it->second));
    }
    const auto a = analyzeSurface(box, runs->runRows, runs->runValues, c_.target.mean, rule);
    fit_ = SurfaceFit{a, box, significant, rule};
    for (std::size_t k = 0; k < significant.size(); ++k) chosen[significant[k]] = a.chosen[k];
    report_["surface"] = {{"design", designJson(box, runs->points, c_.response)},
                          {"analysis", analysisJson(a.analysis)},
                          {"target_curve", a.curve},
                          {"chosen", a.chosen},
                          {"predicted_deg", a.predicted},
                          {"rule", {{"closest_to", c_.solve.closestTo}}},
                          {"residuals", residualsJson(a.analysis)},
                          {"uncertainty", surfaceUncertaintyJson(a, c_.verification.repeats)}};
    return chosen;
  }

  // One verification round at `point`: its runs, the report's verification section for it, and
  // its line in the rounds' table. Returns the round's statistics, or nothing under --plan.
  std::optional<Verification> verificationRound(int round, const std::vector<double>& point, bool beyondBox,
                                                json& roundsJson) {
    const auto& v = c_.verification;
    std::vector<json> points;
    std::vector<unsigned> seeds;
    for (unsigned i = 0; i < v.repeats; ++i) {
      seeds.push_back(v.firstSeed + static_cast<unsigned>(round) * v.repeats + i);
      points.push_back(pointConfig(c_, point, seeds.back()));
      // A per-stage override: render the verification heaps (for the report) without rendering
      // every design run. It is part of the run's config, hence of its hash.
      if (v.render) points.back()["output"]["render"] = *v.render;
    }
    std::vector<std::string> hashes;
    const std::string stage = round == 0 ? "verification" : "verification-" + std::to_string(round + 1);
    const auto y = runStage(stage, points, &hashes);
    if (!y) return std::nullopt;
    std::vector<double> values;
    std::vector<unsigned> kept;
    json heaps = json::array();
    for (std::size_t i = 0; i < y->size(); ++i) {
      if (!(*y)[i]) continue;
      values.push_back((*y)[i]->response);
      kept.push_back(seeds[i]);
      heaps.push_back(heapRunJson(seeds[i], hashes[i], *store_.result(hashes[i]), store_.workdir()));
    }
    const auto r = verify(values, c_.target, v.alpha);
    roundsJson.push_back({{"round", round + 1},
                          {"point", point},
                          {"predicted_deg", jsonNumber(predicted(point))},
                          {"mean_deg", r.mean},
                          {"sd_deg", r.sd},
                          {"n", values.size()},
                          {"mean_relative_error_pct", r.meanRelativeErrorPct},
                          {"beyond_surface_box", beyondBox}});
    report_["verification"] = verificationJson(r, values, kept, c_.target, v.alpha);
    report_["verification"]["rendered"] = points.front()["output"]["render"];
    report_["verification"]["runs"] = heaps;
    return r;
  }

  // Verification (Tables 14–16) at the chosen point. With "rounds" > 1 and a fitted surface, a
  // round whose mean misses the target by more than "tolerance_pct" moves the point: the surface's
  // level is taken as off by what the round measured (mean − prediction), and the surface is
  // solved again for the target minus that offset; the next round verifies there with new seeds.
  // Where the design's box cannot reach that target, the box widened by half its width on each
  // side (within the factors' ranges) is tried: a fit whose best point lies on the box's edge
  // would otherwise be stuck there, and the next round measures the extrapolated point.
  // The report's verification is the last round's. Returns the verified point.
  std::optional<std::vector<double>> verification(std::vector<double> point) {
    const auto& v = c_.verification;
    if (v.skip) {
      report_["verification"] = {{"skipped", true}};
      return point;
    }
    json roundsJson = json::array();
    bool beyondBox = false;  // the round's point lies outside the surface design's box
    for (int round = 0;; ++round) {
      const auto r = verificationRound(round, point, beyondBox, roundsJson);
      if (!r) return std::nullopt;
      if (round + 1 >= static_cast<int>(v.rounds) || r->meanRelativeErrorPct <= v.tolerancePct || !fit_) break;
      SurfaceAnalysis moved = fit_->analysis;
      std::vector<doe::Factor> limits;
      for (const auto i : fit_->significant) limits.push_back(c_.factors[i].factor);
      try {
        beyondBox = solveForRound(moved, fit_->box, limits, c_.target.mean - (r->mean - predicted(point)), fit_->rule);
      } catch (const std::exception& e) {
        roundsJson.back()["not_moved"] = e.what();
        break;
      }
      for (std::size_t k = 0; k < fit_->significant.size(); ++k) point[fit_->significant[k]] = moved.chosen[k];
    }
    report_["verification"]["rounds"] = roundsJson;
    report_["verification"]["tolerance_pct"] = v.tolerancePct;
    return point;
  }

  // The fitted surface's prediction at a full point (NaN without a fit).
  double predicted(const std::vector<double>& point) const {
    if (!fit_) return std::numeric_limits<double>::quiet_NaN();
    std::vector<double> x;
    for (const auto i : fit_->significant) x.push_back(point[i]);
    return fit_->analysis.model.predict(x);
  }

  // A surface level that is an ascent step up to rounding (centre ± step) takes the step's exact
  // value, so that the run's config, hence its hash, is the ascent's and it is not run twice.
  double onPath(std::size_t factor, double value) const {
    for (const auto& step : path_)
      if (std::abs(step[factor] - value) <= 1e-9 * std::max(1.0, std::abs(value))) return step[factor];
    return value;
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
  std::optional<PlannedStage> planned_;

  const CalibrateConfig& c_;
  const CalibrationOptions& o_;
  const CalibrationProgress& progress_;
  RunStore store_;
  CalibrationTiming timing_{store_};  // after store_, which it reads
  json report_;
};

}  // namespace

CalibrationOutcome runCalibration(const CalibrateConfig& config, const CalibrationOptions& options,
                                  const CalibrationProgress& progress) {
  fs::create_directories(options.workdir);
  return Calibration(config, options, progress).run();
}

}  // namespace repose::cli
