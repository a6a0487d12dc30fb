#include "stage_runner.h"

#include <chrono>
#include <csignal>
#include <stdexcept>

#include "calibration_json.h"
#include "doe_json.h"
#include "executor.h"
#include "interrupt.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

StageRunner::StageRunner(const CalibrateConfig& config, const CalibrationOptions& options,
                         const CalibrationProgress& progress, json& report)
    : c_(config), o_(options), progress_(progress), report_(report), store_(options.workdir) {}

// The response of a finished run: its geometric or its image angle (docs/CALIBRATE.md
// "response"); a run without the image angle it should have is an error saying why.
std::optional<FinishedRun> StageRunner::finished(const json& result, std::string& error) const {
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
StageRuns StageRunner::runStage(const std::string& stage, const std::vector<json>& points,
                                std::vector<std::string>* hashesOut) {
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
void StageRunner::execute(const std::string& stage, const fs::path& manifest, const std::vector<int>& pending,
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
                           (InterruptGuard::signal() == SIGTERM ? "SIGTERM" : "SIGINT") + " in stage " + stage + " (" +
                           std::to_string(done) + " of " + std::to_string(hashes.size()) +
                           " runs finished, the others kept at their last finished stage); rerun the same "
                           "command to continue");
}

// Runs a design stage: every design point (all factors given) with each of the stage's
// replicate fills (seeds base_seed, base_seed + 1, …).
// `coords` are the points in the coordinates the stage's model uses (the design's own factors).
std::optional<DesignRuns> StageRunner::runDesign(const std::string& stage, unsigned replicates,
                                                 const doe::Matrix& design, const doe::Matrix& coords) {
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

std::optional<StageRunner::Round> StageRunner::verificationRound(int round, const std::vector<double>& point,
                                                                 double predictedDeg, bool beyondBox,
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
                        {"predicted_deg", jsonNumber(predictedDeg)},
                        {"mean_deg", r.mean},
                        {"sd_deg", r.sd},
                        {"n", values.size()},
                        {"mean_relative_error_pct", r.meanRelativeErrorPct},
                        {"beyond_surface_box", beyondBox}});
  report_["verification"] = verificationJson(r, values, kept, c_.target, v.alpha);
  report_["verification"]["rendered"] = points.front()["output"]["render"];
  report_["verification"]["runs"] = heaps;
  return Round{r, values};
}

}  // namespace repose::cli
