#include "paper_strategy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "calibration_json.h"
#include "calibration_stages.h"
#include "calibration_uncertainty.h"
#include "doe_json.h"

namespace repose::cli {

using nlohmann::json;

namespace {

class PaperStrategy {
 public:
  PaperStrategy(const CalibrateConfig& c, StageRunner& runner, json& report)
      : c_(c), runner_(runner), report_(report) {}

  std::optional<std::vector<double>> run() {
    const auto significant = screening();
    if (!significant) return std::nullopt;
    const auto surfaceBox = ascent(*significant);
    if (!surfaceBox) return std::nullopt;
    const auto chosen = surface(*significant, *surfaceBox);
    if (!chosen) return std::nullopt;
    return verification(*chosen);
  }

 private:
  // The lab mean's standard error (0 for a target given without its repeats).
  double targetStandardError() const {
    return c_.target.n > 0 ? c_.target.sd / std::sqrt(static_cast<double>(c_.target.n)) : 0.0;
  }

  // Factor names were checked at load (calibrate_checks.cpp).
  std::size_t factorIndex(const std::string& name) const {
    if (const auto i = c_.factorIndex(name)) return *i;
    throw std::logic_error("no factor named '" + name + "'");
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
    const auto runs = runner_.runDesign("screening", s.replicates, design, design);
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
    const auto runs = runner_.runDesign("ascent", c_.ascent.replicates, path, path);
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
    const auto runs = runner_.runDesign("surface", s.replicates, full, local);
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
                          {"uncertainty", surfaceUncertaintyJson(a, c_.verification.repeats)},
                          {"band", surfaceBandJson(a, c_.target.mean, targetStandardError())}};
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
  std::optional<std::vector<double>> verification(std::vector<double> point) {
    const auto& v = c_.verification;
    if (v.skip) {
      report_["verification"] = {{"skipped", true}};
      return point;
    }
    json roundsJson = json::array();
    bool beyondBox = false;  // the round's point lies outside the surface design's box
    for (int round = 0;; ++round) {
      const auto r = runner_.verificationRound(round, point, predicted(point), beyondBox, roundsJson);
      if (!r) return std::nullopt;
      const Verification& stats = r->statistics;
      if (round + 1 >= static_cast<int>(v.rounds) || stats.meanRelativeErrorPct <= v.tolerancePct || !fit_) break;
      SurfaceAnalysis moved = fit_->analysis;
      std::vector<doe::Factor> limits;
      for (const auto i : fit_->significant) limits.push_back(c_.factors[i].factor);
      try {
        beyondBox =
            solveForRound(moved, fit_->box, limits, c_.target.mean - (stats.mean - predicted(point)), fit_->rule);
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

  const CalibrateConfig& c_;
  StageRunner& runner_;
  json& report_;
};

}  // namespace

std::optional<std::vector<double>> runPaperStrategy(const CalibrateConfig& config, StageRunner& runner, json& report) {
  return PaperStrategy(config, runner, report).run();
}

}  // namespace repose::cli
