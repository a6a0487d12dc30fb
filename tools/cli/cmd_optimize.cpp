#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "commands.h"
#include "doe_json.h"
#include "errors.h"
#include "repose/doe/optimize.h"
#include "text_table.h"

namespace repose::cli {

namespace {

struct OptimizeOptions {
  std::vector<std::string> models;
  std::string target;
  std::vector<std::string> goals;
  std::vector<std::string> bounds;
  std::vector<std::string> plane;
  std::size_t points = 21;
  std::size_t grid = 201;
  std::size_t solutions = 5;
  std::size_t starts = 24;
  std::uint64_t seed = 1;
  std::string output;
  bool json = false;
};

// Refuses nan and inf here, before they reach the curve search or GSL's simplex.
double parseNumber(const std::string& s, const std::string& what) {
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) throw UsageError(what + ": '" + s + "' is not a number");
  } catch (const std::logic_error&) {  // stod: std::invalid_argument, std::out_of_range
    throw UsageError(what + ": '" + s + "' is not a number");
  }
  if (!std::isfinite(v)) throw UsageError(what + ": '" + s + "' is not a finite number");
  return v;
}

std::size_t factorIndex(const doe::ResponseModel& m, const std::string& name, const std::string& what) {
  for (std::size_t f = 0; f < m.factors.size(); ++f)
    if (m.factors[f].name == name) return f;
  std::string known;
  for (const auto& f : m.factors) known += (known.empty() ? "" : ", ") + f.name;
  throw UsageError(what + ": unknown factor '" + name + "' (factors: " + known + ")");
}

// "A=0.3:0.5" entries over the model's own ranges.
std::vector<doe::Range> parseBounds(const OptimizeOptions& o, const doe::ResponseModel& m) {
  std::vector<doe::Range> b;
  for (const auto& f : m.factors) b.push_back({f.low, f.high});
  for (const auto& entry : o.bounds) {
    const auto eq = entry.find('='), colon = entry.find(':');
    if (eq == std::string::npos || colon == std::string::npos || colon < eq)
      throw UsageError("--bounds: '" + entry + "' is not NAME=LOW:HIGH");
    const auto f = factorIndex(m, entry.substr(0, eq), "--bounds");
    b[f] = {parseNumber(entry.substr(eq + 1, colon - eq - 1), "--bounds " + entry),
            parseNumber(entry.substr(colon + 1), "--bounds " + entry)};
    if (!(b[f].low < b[f].high)) throw UsageError("--bounds: '" + entry + "': low must be below high");
  }
  return b;
}

// "target=19.54", "max", "min", "range=LOW:HIGH"; limits default to the observed response range.
doe::ResponseGoal parseGoal(const std::string& text, const doe::ResponseModel& m) {
  doe::ResponseGoal g;
  g.low = m.observedMin;
  g.high = m.observedMax;
  if (text == "max" || text == "maximize")
    g.goal = doe::Goal::maximize;
  else if (text == "min" || text == "minimize")
    g.goal = doe::Goal::minimize;
  else if (text.rfind("target=", 0) == 0) {
    g.goal = doe::Goal::target;
    g.target = parseNumber(text.substr(7), "--goal " + text);
    g.low = std::min(g.low, g.target);
    g.high = std::max(g.high, g.target);
  } else if (text.rfind("range=", 0) == 0) {
    g.goal = doe::Goal::inRange;
    const auto colon = text.find(':');
    if (colon == std::string::npos) throw UsageError("--goal: '" + text + "' is not range=LOW:HIGH");
    g.low = parseNumber(text.substr(6, colon - 6), "--goal " + text);
    g.high = parseNumber(text.substr(colon + 1), "--goal " + text);
  } else {
    throw UsageError("--goal: '" + text + "' is not max, min, target=VALUE or range=LOW:HIGH");
  }
  if (!(g.low < g.high)) throw UsageError("--goal " + text + ": the response range is empty");
  return g;
}

// Evenly spaced along the branch (normalised arc length), always keeping both ends.
std::vector<std::vector<double>> thin(const std::vector<std::vector<double>>& pts, std::size_t count,
                                      const std::vector<doe::Range>& b) {
  if (pts.size() <= count || count < 2) return pts;
  std::vector<double> s{0};
  for (std::size_t i = 1; i < pts.size(); ++i) {
    double d = 0;
    for (std::size_t f = 0; f < b.size(); ++f) d += std::pow((pts[i][f] - pts[i - 1][f]) / (b[f].high - b[f].low), 2);
    s.push_back(s.back() + std::sqrt(d));
  }
  std::vector<std::vector<double>> out;
  std::size_t j = 0;
  for (std::size_t c = 0; c < count; ++c) {
    const double want = s.back() * static_cast<double>(c) / static_cast<double>(count - 1);
    while (j + 1 < pts.size() && std::abs(s[j + 1] - want) <= std::abs(s[j] - want)) ++j;
    if (out.empty() || out.back() != pts[j]) out.push_back(pts[j]);
  }
  return out;
}

// The models' goals: --target for one model, or one --goal per model.
std::vector<doe::ResponseGoal> readGoals(const OptimizeOptions& o, const std::vector<doe::ResponseModel>& models) {
  const auto& first = models.front();
  std::vector<doe::ResponseGoal> goals;
  if (!o.target.empty()) {
    if (models.size() != 1 || !o.goals.empty())
      throw UsageError("--target is for one model; with several, give one --goal per model");
    const double target = parseNumber(o.target, "--target");
    goals.push_back(parseGoal("target=" + o.target, first));
    goals.back().target = target;
  } else {
    if (o.goals.size() != models.size())
      throw UsageError("give --target VALUE, or one --goal per model (" + std::to_string(models.size()) + ")");
    for (std::size_t m = 0; m < models.size(); ++m) goals.push_back(parseGoal(o.goals[m], models[m]));
  }
  return goals;
}

std::vector<std::string> extrapolationWarnings(const std::vector<doe::Range>& bounds, const doe::ResponseModel& m) {
  std::vector<std::string> warnings;
  for (std::size_t f = 0; f < bounds.size(); ++f) {
    const auto& factor = m.factors[f];
    if (bounds[f].low < factor.low || bounds[f].high > factor.high)
      warnings.push_back("--bounds " + factor.name + "=" + formatNumber(bounds[f].low, 8) + ":" +
                         formatNumber(bounds[f].high, 8) + " reaches beyond the model's range of " + factor.name +
                         " (" + formatNumber(factor.low, 8) + " to " + formatNumber(factor.high, 8) +
                         "): the predictions there are extrapolated");
  }
  return warnings;
}

// What `optimize` found: the target curve (one model with a target over two or more factors) and
// the desirability optima.
struct Optimum {
  std::vector<doe::ResponseModel> models;
  std::vector<doe::ResponseGoal> goals;
  std::vector<doe::Range> bounds;
  std::vector<std::string> warnings;
  bool hasCurve = false;
  doe::TargetCurveOptions curveOptions;
  doe::TargetCurve curve;
  std::vector<doe::DesirabilitySolution> solutions;
};

Optimum optimize(const OptimizeOptions& o) {
  Optimum r;
  for (const auto& file : o.models) r.models.push_back(readModelFile(file));
  const auto& first = r.models.front();
  for (const auto& m : r.models) {
    bool same = m.factors.size() == first.factors.size();
    for (std::size_t f = 0; same && f < m.factors.size(); ++f) same = m.factors[f].name == first.factors[f].name;
    if (!same) throw UsageError("the models must have the same factors in the same order");
  }
  r.goals = readGoals(o, r.models);
  r.bounds = parseBounds(o, first);
  r.warnings = extrapolationWarnings(r.bounds, first);
  for (const auto& w : r.warnings) std::cerr << "repose: warning: " << w << '\n';
  r.hasCurve = r.models.size() == 1 && r.goals[0].goal == doe::Goal::target && first.factors.size() >= 2;
  r.curveOptions.grid = o.grid;
  if (!o.plane.empty()) {
    if (o.plane.size() != 2) throw UsageError("--plane: give two factors, e.g. A,B");
    r.curveOptions.xFactor = factorIndex(first, o.plane[0], "--plane");
    r.curveOptions.yFactor = factorIndex(first, o.plane[1], "--plane");
  }
  if (r.hasCurve) r.curve = doe::targetCurve(first, r.goals[0].target, r.bounds, r.curveOptions);
  r.solutions = doe::maximizeDesirability(r.models, r.goals, r.bounds, {o.starts, o.seed});
  return r;
}

nlohmann::json optimumJson(const OptimizeOptions& o, const Optimum& r) {
  const auto& first = r.models.front();
  nlohmann::json j;
  j["responses"] = nlohmann::json::array();
  for (const auto& m : r.models) j["responses"].push_back(m.response);
  j["bounds"] = nlohmann::json::object();
  for (std::size_t f = 0; f < r.bounds.size(); ++f)
    j["bounds"][first.factors[f].name] = {r.bounds[f].low, r.bounds[f].high};
  auto pointJson = [&](const std::vector<double>& p) {
    nlohmann::json pj = nlohmann::json::object();
    for (std::size_t f = 0; f < p.size(); ++f) pj[first.factors[f].name] = p[f];
    return pj;
  };
  j["warnings"] = r.warnings;
  if (r.hasCurve) {
    j["target"] = r.goals[0].target;
    j["curve"] = {{"points_found", r.curve.pointCount()},
                  {"predicted_range", {r.curve.lowest, r.curve.highest}},
                  {"branches", nlohmann::json::array()}};
    for (const auto& branch : r.curve.branches) {
      auto bj = nlohmann::json::array();
      for (const auto& p : thin(branch, o.points, r.bounds)) {
        auto pj = pointJson(p);
        pj["predicted"] = first.predict(p);
        bj.push_back(pj);
      }
      j["curve"]["branches"].push_back(bj);
    }
  }
  j["solutions"] = nlohmann::json::array();
  for (std::size_t s = 0; s < r.solutions.size() && s < o.solutions; ++s)
    j["solutions"].push_back({{"settings", pointJson(r.solutions[s].settings)},
                              {"predicted", r.solutions[s].responses},
                              {"desirability", r.solutions[s].individual},
                              {"overall_desirability", r.solutions[s].overall}});
  return j;
}

std::string curveText(const OptimizeOptions& o, const Optimum& r) {
  const auto& first = r.models.front();
  const auto& curve = r.curve;
  std::string text =
      "Settings where " + first.response + " = " + formatNumber(r.goals[0].target, 8) + " inside the bounds: ";
  if (curve.branches.empty())
    text += "none: on the search grid of " + first.factors[r.curveOptions.xFactor].name + " and " +
            first.factors[r.curveOptions.yFactor].name + " the model predicts " + formatNumber(curve.lowest, 6) +
            " to " + formatNumber(curve.highest, 6) + "\n";
  else
    text += std::to_string(curve.branches.size()) + " curve branch(es), points along each:\n";
  std::vector<std::string> header;
  for (const auto& f : first.factors) header.push_back(f.name);
  header.push_back("predicted");
  for (std::size_t bi = 0; bi < curve.branches.size(); ++bi) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : thin(curve.branches[bi], o.points, r.bounds)) {
      std::vector<std::string> cells;
      for (double v : p) cells.push_back(formatNumber(v, 6));
      cells.push_back(formatNumber(first.predict(p), 8));
      rows.push_back(cells);
    }
    text += "\nbranch " + std::to_string(bi + 1) + "\n" + formatTable(header, rows);
  }
  return text + "\n";
}

std::string optimumText(const OptimizeOptions& o, const Optimum& r) {
  std::string text = r.hasCurve ? curveText(o, r) : "";
  text += "Desirability optima (Derringer-Suich), best first:\n";
  std::vector<std::string> header;
  for (const auto& f : r.models.front().factors) header.push_back(f.name);
  for (const auto& m : r.models) header.push_back(m.response);
  header.push_back("D");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t s = 0; s < r.solutions.size() && s < o.solutions; ++s) {
    std::vector<std::string> cells;
    for (double v : r.solutions[s].settings) cells.push_back(formatNumber(v, 6));
    for (double v : r.solutions[s].responses) cells.push_back(formatNumber(v, 7));
    cells.push_back(formatNumber(r.solutions[s].overall, 4));
    rows.push_back(cells);
  }
  return text + formatTable(header, rows);
}

void runOptimize(const OptimizeOptions& o) {
  const auto r = optimize(o);
  const std::string text = o.json ? optimumJson(o, r).dump(2) + "\n" : optimumText(o, r);
  if (o.output.empty())
    std::cout << text;
  else
    writeFileAtomically(o.output, text);
}

}  // namespace

void addOptimizeCommand(CLI::App& app) {
  auto o = std::make_shared<OptimizeOptions>();
  auto* sub =
      app.add_subcommand("optimize", "Settings that hit a target response (the target curve) or maximise desirability");
  sub->add_option("models", o->models, "model JSON files written by 'repose analyze --save-model'")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--target", o->target, "target response (one model)");
  sub->add_option("--goal", o->goals, "per model: max, min, target=VALUE or range=LOW:HIGH")->delimiter(',');
  sub->add_option("--bounds", o->bounds, "factor ranges NAME=LOW:HIGH (default: the model's coded range)")
      ->delimiter(',');
  sub->add_option("--plane", o->plane, "the two factors spanning the target curve (default: the first two)")
      ->delimiter(',');
  sub->add_option("--points", o->points, "points printed along each curve branch")->capture_default_str();
  sub->add_option("--grid", o->grid, "grid points per axis of the curve search")
      ->capture_default_str()
      ->check(CLI::Range(3, 5001));
  sub->add_option("--solutions", o->solutions, "desirability optima printed")->capture_default_str();
  sub->add_option("--starts", o->starts, "Nelder-Mead starts")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{10000}));
  sub->add_option("--seed", o->seed, "seed of the starts")->capture_default_str();
  sub->add_option("-o,--output", o->output, "write to this file instead of stdout");
  sub->add_flag("--json", o->json, "print JSON");
  sub->callback([o] { runOptimize(*o); });
}

}  // namespace repose::cli
