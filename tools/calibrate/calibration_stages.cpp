#include "calibration_stages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "repose/doe/design.h"
#include "repose/doe/stats_describe.h"
#include "repose/doe/stats_student_t.h"
#include "repose/doe/stats_variance_ratio.h"
#include "repose/doe/terms.h"

namespace repose::cli {

namespace {

std::vector<std::string> namesOf(const std::vector<doe::Factor>& factors) {
  std::vector<std::string> names;
  for (const auto& f : factors) names.push_back(f.name);
  return names;
}

}  // namespace

double DesignPoint::mean() const {
  return values.empty() ? std::numeric_limits<double>::quiet_NaN() : doe::summarize(values).mean;
}

doe::Matrix screeningDesign(const std::vector<doe::Factor>& factors, std::size_t runs, std::size_t centrePoints) {
  return doe::decode(doe::withCentrePoints(doe::plackettBurman(runs, factors.size()), centrePoints), factors);
}

ScreeningAnalysis analyzeScreening(const std::vector<doe::Factor>& factors, const doe::Matrix& actual,
                                   const std::vector<double>& y, double alpha) {
  ScreeningAnalysis s;
  s.analysis = doe::analyze(actual, y, factors, doe::ModelTerms::linear(namesOf(factors)));
  for (std::size_t i = 0; i < factors.size(); ++i)
    for (const auto& row : s.analysis.anova)
      if (row.source == factors[i].name && row.p < alpha) s.significant.push_back(i);
  return s;
}

doe::Matrix ascentPath(const std::vector<doe::Factor>& factors, const std::vector<std::size_t>& significant,
                       std::size_t steps) {
  if (steps < 1) throw std::invalid_argument("the steepest ascent needs at least 1 step");
  std::vector<double> start, step;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const bool moves = std::find(significant.begin(), significant.end(), i) != significant.end();
    start.push_back(moves ? factors[i].low : factors[i].centre());
    step.push_back(moves ? (factors[i].high - factors[i].low) / static_cast<double>(steps) : 0.0);
  }
  return doe::stepPath(start, step, steps + 1);
}

AscentChoice chooseAscentStep(const std::vector<double>& y, double target) {
  if (y.empty()) throw std::invalid_argument("the steepest ascent has no responses");
  AscentChoice c;
  for (const double v : y) c.relativeErrorPct.push_back(std::abs(v - target) / target * 100.0);
  c.best = static_cast<std::size_t>(std::min_element(c.relativeErrorPct.begin(), c.relativeErrorPct.end()) -
                                    c.relativeErrorPct.begin());
  return c;
}

std::vector<doe::Factor> surfaceFactors(const std::vector<doe::Factor>& factors,
                                        const std::vector<std::size_t>& significant, const doe::Matrix& path,
                                        std::size_t best) {
  std::vector<doe::Factor> surface;
  for (const std::size_t i : significant) {
    const double centre = path.at(best).at(i);
    const double step = path.size() > 1 ? std::abs(path[1][i] - path[0][i]) : factors[i].halfWidth();
    const double lo = std::min(factors[i].low, factors[i].high), hi = std::max(factors[i].low, factors[i].high);
    double low = centre - step, high = centre + step;
    // Table 11 centres its 3x3 grid on the best step; at the edge of the box the range slides in.
    if (low < lo) high += lo - low, low = lo;
    if (high > hi) low -= high - hi, high = hi;
    surface.push_back({factors[i].name, std::max(low, lo), std::min(high, hi)});
  }
  return surface;
}

doe::Matrix surfaceDesign(const std::vector<doe::Factor>& surface, const std::string& kind, std::size_t centrePoints) {
  const std::size_t k = surface.size();
  doe::Matrix coded;
  if (kind == "grid")
    coded = doe::fullFactorial(k, 3);
  else if (kind == "bbd")
    coded = doe::boxBehnken(k);
  else if (kind == "ccd")
    coded = doe::centralComposite(k, {doe::CcdType::faceCentred, doe::CcdAlpha::value, 1.0, 0, 0});
  else
    throw std::invalid_argument("unknown response-surface design '" + kind + "' (valid: grid, bbd, ccd)");
  return doe::decode(doe::withCentrePoints(coded, centrePoints), surface);
}

namespace {

// Roots of a one-factor model on its range: sign changes on a fine grid, refined by bisection.
std::vector<std::vector<double>> roots1d(const doe::ResponseModel& model, const doe::Factor& f, double target) {
  std::vector<std::vector<double>> roots;
  const int n = 400;
  auto g = [&](double x) { return model.predict({x}) - target; };
  double x0 = f.low, g0 = g(x0);
  for (int i = 1; i <= n; ++i) {
    const double x1 = f.low + (f.high - f.low) * i / n, g1 = g(x1);
    if (g0 == 0 || g0 * g1 < 0) {
      double a = x0, b = x1;
      for (int it = 0; it < 80; ++it) {
        const double m = 0.5 * (a + b);
        (g(a) * g(m) <= 0 ? b : a) = m;
      }
      roots.push_back({0.5 * (a + b)});
    }
    x0 = x1, g0 = g1;
  }
  return roots;
}

}  // namespace

SurfaceAnalysis analyzeSurface(const std::vector<doe::Factor>& surface, const doe::Matrix& actual,
                               const std::vector<double>& y, double target, const SolveRule& rule) {
  SurfaceAnalysis s;
  s.analysis = doe::analyze(actual, y, surface, doe::ModelTerms::quadratic(namesOf(surface)));
  s.model = doe::responseModel(s.analysis, "angle_deg", y);
  solveSurface(s, surface, target, rule);
  return s;
}

void solveSurface(SurfaceAnalysis& s, const std::vector<doe::Factor>& surface, double target, const SolveRule& rule) {
  s.curve.clear();
  s.chosen.clear();
  std::vector<doe::Range> bounds;
  for (const auto& f : surface) bounds.push_back({std::min(f.low, f.high), std::max(f.low, f.high)});
  if (surface.size() == 1) {
    s.curve = roots1d(s.model, surface[0], target);
  } else {
    // More than two factors: the curve in the plane of the first two, the rest at their centre.
    const auto curve = doe::targetCurve(s.model, target, bounds);
    for (const auto& branch : curve.branches)
      for (const auto& p : branch) s.curve.push_back(p);
  }
  if (s.curve.empty()) {
    std::ostringstream m;
    m << "the fitted response surface does not reach the target " << target << " deg inside the design's box"
      << " (observed " << s.model.observedMin << " to " << s.model.observedMax
      << " deg): widen the factor ranges or check the target";
    throw std::runtime_error(m.str());
  }
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const auto& p : s.curve) {
    double d = 0;
    for (std::size_t i = 0; i < surface.size(); ++i) {
      const double want = i < rule.closestTo.size() && rule.closestTo[i] ? *rule.closestTo[i] : surface[i].centre();
      const bool given = i < rule.closestTo.size() && rule.closestTo[i].has_value();
      const bool anyGiven =
          std::any_of(rule.closestTo.begin(), rule.closestTo.end(), [](auto& v) { return v.has_value(); });
      if (anyGiven && !given) continue;
      const double c = (p[i] - want) / surface[i].halfWidth();
      d += c * c;
    }
    if (d < bestDistance) bestDistance = d, s.chosen = p;
  }
  s.predicted = s.model.predict(s.chosen);
}

std::vector<doe::Factor> widenedBox(const std::vector<doe::Factor>& box, const std::vector<doe::Factor>& limits) {
  if (limits.size() != box.size()) throw std::invalid_argument("widenedBox: one limit per factor of the box");
  std::vector<doe::Factor> wide;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const double lo = std::min(limits[i].low, limits[i].high), hi = std::max(limits[i].low, limits[i].high);
    const double step = std::abs(box[i].halfWidth());
    const double low = std::min(box[i].low, box[i].high), high = std::max(box[i].low, box[i].high);
    wide.push_back({box[i].name, std::max(lo, low - step), std::min(hi, high + step)});
  }
  return wide;
}

bool solveForRound(SurfaceAnalysis& s, const std::vector<doe::Factor>& box, const std::vector<doe::Factor>& limits,
                   double target, const SolveRule& rule) {
  try {
    solveSurface(s, box, target, rule);
    return false;
  } catch (const std::runtime_error& inBox) {
    const auto wide = widenedBox(box, limits);
    bool wider = false;
    for (std::size_t i = 0; i < box.size(); ++i)
      wider =
          wider || wide[i].low < std::min(box[i].low, box[i].high) || wide[i].high > std::max(box[i].low, box[i].high);
    if (!wider) throw;
    try {
      solveSurface(s, wide, target, rule);
      return true;
    } catch (const std::runtime_error&) {
      std::ostringstream m;
      m << inBox.what() << ", nor inside the box widened by half its width on each side (";
      for (std::size_t i = 0; i < wide.size(); ++i)
        m << (i ? ", " : "") << wide[i].name << " " << wide[i].low << " to " << wide[i].high;
      m << ")";
      throw std::runtime_error(m.str());
    }
  }
}

Verification verify(const std::vector<double>& simulated, const TargetSample& target, double alpha) {
  if (simulated.size() < 2) throw std::invalid_argument("verification needs at least 2 simulated repeats");
  Verification v;
  const auto sim = doe::summarize(simulated);
  v.mean = sim.mean;
  v.sd = std::sqrt(sim.variance);
  for (const double s : simulated) v.relativeErrorPct.push_back(std::abs(s - target.mean) / target.mean * 100.0);
  v.meanRelativeErrorPct = std::abs(sim.mean - target.mean) / target.mean * 100.0;
  const doe::SampleSummary phys{target.n, target.mean, target.sd * target.sd};
  if (target.n >= 2 && target.sd > 0) {
    const auto f = doe::varianceFTest(sim, phys, {1.0, 0.95, alpha});
    v.F = f.F;
    v.pFOneTailed = f.pOneSidedExcel;
    v.pFTwoSided = f.pTwoSided;
    v.varianceDiffers = f.pTwoSided < alpha;
    const auto t = doe::welchTTest(sim, phys, {0.0, 0.95, alpha, false});
    v.t = t.t;
    v.df = t.df;
    v.pT = t.pTwoSided;
  } else {
    // A target without spread: one-sample t-test of the simulated mean against it.
    const auto t = doe::oneSampleTTest(sim, {target.mean, 0.95, alpha, false});
    v.t = t.t;
    v.df = t.df;
    v.pT = t.pTwoSided;
  }
  v.meanDiffers = v.pT < alpha;
  return v;
}

}  // namespace repose::cli
