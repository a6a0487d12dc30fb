#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gsl/gsl_multimin.h>

#include "repose/doe/design.h"
#include "repose/doe/optimize.h"

namespace repose::doe {

namespace {

void checkGoal(const ResponseGoal& g) {
  if (!std::isfinite(g.low) || !std::isfinite(g.high) || (g.goal == Goal::target && !std::isfinite(g.target)))
    throw std::invalid_argument("desirability: the limits and the target must be finite");
  if (!(g.low < g.high)) throw std::invalid_argument("desirability: the low limit must be below the high limit");
  if (!(g.weight > 0) || !(g.weightHigh > 0) || !(g.importance > 0))
    throw std::invalid_argument("desirability: weights and importance must be > 0");
  if (g.goal == Goal::target && (g.target < g.low || g.target > g.high))
    throw std::invalid_argument("desirability: the target must lie between the low and high limits");
}

struct Problem {
  const std::vector<ResponseModel>& models;
  const std::vector<ResponseGoal>& goals;
  const std::vector<Range>& bounds;

  // u ∈ [0, 1]^k ↦ actual settings; outside the box the point is clamped onto it.
  std::vector<double> settings(const gsl_vector* u) const {
    std::vector<double> x(bounds.size());
    for (std::size_t f = 0; f < bounds.size(); ++f) {
      const double t = std::clamp(gsl_vector_get(u, f), 0.0, 1.0);
      x[f] = bounds[f].low + t * (bounds[f].high - bounds[f].low);
    }
    return x;
  }

  // −D where D > 0; where some dᵢ = 0, D is flat, so the objective is instead the distance
  // (in units of each goal's range) to the acceptable region, which leads the simplex back in.
  double objective(const std::vector<double>& x, double& D) const {
    double logSum = 0, rSum = 0, outside = 0;
    for (std::size_t m = 0; m < models.size(); ++m) {
      const double y = models[m].predict(x);
      if (!std::isfinite(y)) {
        // A huge box can overflow the polynomial; GSL's simplex stops at a non-finite value.
        D = 0;
        return std::numeric_limits<double>::max();
      }
      const auto& g = goals[m];
      const double d = desirability(g, y);
      rSum += g.importance;
      if (d <= 0) {
        const double span = g.high - g.low;
        if (g.goal == Goal::maximize || y < g.low) outside += std::max(g.low - y, 0.0) / span;
        if (g.goal == Goal::minimize || y > g.high) outside += std::max(y - g.high, 0.0) / span;
        outside += 1e-12;
      } else {
        logSum += g.importance * std::log(d);
      }
    }
    D = outside > 0 ? 0 : std::exp(logSum / rSum);
    return outside > 0 ? outside : -D;
  }
};

double gslObjective(const gsl_vector* u, void* params) {
  const auto* p = static_cast<const Problem*>(params);
  double D = 0;
  return p->objective(p->settings(u), D);
}

}  // namespace

double desirability(const ResponseGoal& g, double y) {
  checkGoal(g);
  switch (g.goal) {  // Derringer & Suich 1980, eq. 3 (maximize), 4 (target); minimize mirrors 3
    case Goal::maximize:
      if (y <= g.low) return 0;
      if (y >= g.high) return 1;
      return std::pow((y - g.low) / (g.high - g.low), g.weight);
    case Goal::minimize:
      if (y >= g.high) return 0;
      if (y <= g.low) return 1;
      return std::pow((g.high - y) / (g.high - g.low), g.weight);
    case Goal::target:
      if (y < g.low || y > g.high) return 0;
      if (y <= g.target) return g.target == g.low ? 1 : std::pow((y - g.low) / (g.target - g.low), g.weight);
      return g.target == g.high ? 1 : std::pow((g.high - y) / (g.high - g.target), g.weightHigh);
    case Goal::inRange:
      return (y >= g.low && y <= g.high) ? 1 : 0;
  }
  return 0;
}

std::vector<DesirabilitySolution> maximizeDesirability(const std::vector<ResponseModel>& models,
                                                       const std::vector<ResponseGoal>& goals,
                                                       const std::vector<Range>& bounds,
                                                       const DesirabilityOptions& options) {
  if (models.empty() || models.size() != goals.size())
    throw std::invalid_argument("desirability: one goal per model is needed");
  const std::size_t k = models.front().factors.size();
  for (const auto& m : models)
    if (m.factors.size() != k) throw std::invalid_argument("desirability: the models must share their factors");
  if (bounds.size() != k)
    throw std::invalid_argument("desirability: " + std::to_string(bounds.size()) + " bounds for " + std::to_string(k) +
                                " factors");
  for (const auto& g : goals) checkGoal(g);
  for (std::size_t f = 0; f < k; ++f) {
    if (!std::isfinite(bounds[f].low) || !std::isfinite(bounds[f].high))
      throw std::invalid_argument("bounds of " + models.front().factors[f].name + " must be finite");
    if (!(bounds[f].low < bounds[f].high))
      throw std::invalid_argument("bounds of " + models.front().factors[f].name + ": low must be below high");
  }

  const Problem problem{models, goals, bounds};
  const Matrix starts = latinHypercube(std::max<std::size_t>(options.starts, 2), k, options.seed);
  gsl_multimin_function fn{&gslObjective, k, const_cast<Problem*>(&problem)};
  gsl_multimin_fminimizer* s = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, k);
  gsl_vector* x = gsl_vector_alloc(k);
  gsl_vector* step = gsl_vector_alloc(k);
  std::vector<DesirabilitySolution> found;
  for (const auto& start : starts) {
    for (std::size_t f = 0; f < k; ++f) {
      gsl_vector_set(x, f, 0.5 * (start[f] + 1));
      gsl_vector_set(step, f, 0.1);
    }
    // Restart the simplex where it stopped until that no longer helps: a simplex squeezed against
    // the bounds (where clamping makes the objective flat) can stop short of the optimum.
    double best = std::numeric_limits<double>::infinity();
    for (int restart = 0; restart < 10; ++restart) {
      gsl_multimin_fminimizer_set(s, &fn, x, step);
      for (int it = 0; it < 2000; ++it) {
        if (gsl_multimin_fminimizer_iterate(s)) break;
        if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), 1e-10) == GSL_SUCCESS) break;
      }
      const double value = gsl_multimin_fminimizer_minimum(s);
      for (std::size_t f = 0; f < k; ++f) {
        gsl_vector_set(x, f, std::clamp(gsl_vector_get(gsl_multimin_fminimizer_x(s), f), 0.0, 1.0));
        gsl_vector_set(step, f, 0.02);
      }
      if (!(value < best - 1e-12)) break;
      best = value;
    }
    DesirabilitySolution sol;
    sol.settings = problem.settings(x);
    problem.objective(sol.settings, sol.overall);
    for (std::size_t m = 0; m < models.size(); ++m) {
      sol.responses.push_back(models[m].predict(sol.settings));
      sol.individual.push_back(desirability(goals[m], sol.responses.back()));
    }
    // Distinct optima only: a solution within 1e-4 of the box size of a better one is the same.
    bool duplicate = false;
    for (const auto& other : found) {
      double dist = 0;
      for (std::size_t f = 0; f < k; ++f)
        dist = std::max(dist, std::abs(other.settings[f] - sol.settings[f]) / (bounds[f].high - bounds[f].low));
      duplicate = duplicate || dist < 1e-4;
    }
    if (!duplicate) found.push_back(std::move(sol));
  }
  gsl_vector_free(step);
  gsl_vector_free(x);
  gsl_multimin_fminimizer_free(s);
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.overall > b.overall; });
  return found;
}

}  // namespace repose::doe
