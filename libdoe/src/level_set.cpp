#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <gsl/gsl_multimin.h>

#include "repose/doe/level_set.h"
#include "repose/doe/stats_distributions.h"

namespace repose::doe {

namespace {

void checkTarget(const LevelSetTarget& t) {
  if (!std::isfinite(t.value)) throw std::invalid_argument("level set: the target must be finite");
  if (!(t.tolerance > 0) || !std::isfinite(t.tolerance))
    throw std::invalid_argument("level set: the tolerance must be positive and finite");
  if (!(t.standardError >= 0) || !std::isfinite(t.standardError))
    throw std::invalid_argument("level set: the target's standard error must be >= 0 and finite");
  if (!(t.confidence > 0 && t.confidence < 1))
    throw std::invalid_argument("level set: the band's confidence must lie in (0, 1)");
}

void checkCandidates(const GaussianProcess& gp, const Matrix& candidates) {
  if (candidates.empty()) throw std::invalid_argument("level set: no candidate settings");
  for (const auto& c : candidates)
    if (c.size() != gp.factors())
      throw std::invalid_argument("level set: a candidate of " + std::to_string(c.size()) + " values for " +
                                  std::to_string(gp.factors()) + " factors");
}

double normalDensity(double z) {
  return std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi);
}

struct Polish {
  const GaussianProcess& gp;
  const LevelSetTarget& target;

  std::vector<double> point(const gsl_vector* v) const {
    std::vector<double> p(v->size);
    for (std::size_t i = 0; i < v->size; ++i) p[i] = std::clamp(gsl_vector_get(v, i), -1.0, 1.0);
    return p;
  }
};

double expectedSquaredError(const GpPrediction& p, const LevelSetTarget& target) {
  return (p.mean - target.value) * (p.mean - target.value) + p.sdMean * p.sdMean;
}

double polishObjective(const gsl_vector* v, void* params) {
  const auto& s = *static_cast<const Polish*>(params);
  return expectedSquaredError(s.gp.predict(s.point(v)), s.target);
}

}  // namespace

double probabilityWithinTolerance(const GpPrediction& p, const LevelSetTarget& target) {
  checkTarget(target);
  const double high = target.value + target.tolerance, low = target.value - target.tolerance;
  if (!(p.sdMean > 0)) return (p.mean >= low && p.mean <= high) ? 1.0 : 0.0;
  return normalCdf(high, p.mean, p.sdMean) - normalCdf(low, p.mean, p.sdMean);
}

bool inBand(const GpPrediction& p, const LevelSetTarget& target) {
  checkTarget(target);
  const double z = normalQuantile(1 - (1 - target.confidence) / 2);
  return std::abs(p.mean - target.value) <=
         z * std::sqrt(p.sdMean * p.sdMean + target.standardError * target.standardError);
}

std::vector<std::size_t> levelSetBatch(const GaussianProcess& gp, const Matrix& candidates,
                                       const LevelSetTarget& target, std::size_t batch) {
  checkTarget(target);
  checkCandidates(gp, candidates);
  if (batch == 0 || batch > candidates.size())
    throw std::invalid_argument("level set: a batch of " + std::to_string(batch) + " from " +
                                std::to_string(candidates.size()) + " candidates");
  auto [mean, covariance] = gp.joint(candidates);
  const double noise = gp.hyperparameters().noiseVariance;
  // Below this a candidate's variance is the factorisation's rounding: a point already run
  // without noise, which no new run there can teach anything.
  const double negligible = 1e-12 * gp.hyperparameters().signalVariance;
  const auto m = static_cast<Eigen::Index>(candidates.size());
  std::vector<bool> taken(candidates.size(), false);
  std::vector<std::size_t> picks;
  for (std::size_t b = 0; b < batch; ++b) {
    Eigen::VectorXd weight(m);
    for (Eigen::Index r = 0; r < m; ++r) {
      const double s = std::sqrt(std::max(covariance(r, r), 0.0) + target.tolerance * target.tolerance);
      weight(r) = normalDensity((mean(r) - target.value) / s) / s;
    }
    const Eigen::VectorXd reduction = covariance.array().square().matrix().transpose() * weight;
    Eigen::Index best = -1;
    double bestScore = -1;
    for (Eigen::Index x = 0; x < m; ++x) {
      if (taken[static_cast<std::size_t>(x)]) continue;
      const double variance = covariance(x, x);
      const double score = variance > negligible ? reduction(x) / (variance + noise) : 0.0;
      if (score > bestScore) {
        bestScore = score;
        best = x;
      }
    }
    taken[static_cast<std::size_t>(best)] = true;
    picks.push_back(static_cast<std::size_t>(best));
    // Condition on a run at the pick whose value is not known yet: the covariance shrinks as it
    // would, the mean stays (Ginsbourger's kriging believer).
    const double denominator = std::max(covariance(best, best) + noise, negligible);
    const Eigen::VectorXd c = covariance.col(best);
    covariance.noalias() -= c * c.transpose() / denominator;
  }
  return picks;
}

LevelSetChoice settingNearestTarget(const GaussianProcess& gp, const Matrix& candidates, const LevelSetTarget& target) {
  checkTarget(target);
  checkCandidates(gp, candidates);
  auto choice = [&](std::vector<double> point) {
    const GpPrediction p = gp.predict(point);
    return LevelSetChoice{std::move(point), p, expectedSquaredError(p, target), probabilityWithinTolerance(p, target)};
  };
  LevelSetChoice best = choice(candidates.front());
  for (std::size_t i = 1; i < candidates.size(); ++i)
    if (auto c = choice(candidates[i]); c.expectedSquaredError < best.expectedSquaredError) best = std::move(c);
  Polish polish{gp, target};
  const std::size_t n = gp.factors();
  gsl_vector* v = gsl_vector_alloc(n);
  gsl_vector* step = gsl_vector_alloc(n);
  for (std::size_t i = 0; i < n; ++i) {
    gsl_vector_set(v, i, best.point[i]);
    gsl_vector_set(step, i, 0.05);
  }
  gsl_multimin_function f{&polishObjective, n, &polish};
  gsl_multimin_fminimizer* s = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, n);
  gsl_multimin_fminimizer_set(s, &f, v, step);
  for (int iteration = 0; iteration < 500; ++iteration) {
    if (gsl_multimin_fminimizer_iterate(s) != GSL_SUCCESS) break;
    if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), 1e-6) == GSL_SUCCESS) break;
  }
  auto polished = choice(polish.point(gsl_multimin_fminimizer_x(s)));
  gsl_multimin_fminimizer_free(s);
  gsl_vector_free(step);
  gsl_vector_free(v);
  if (polished.expectedSquaredError < best.expectedSquaredError) best = std::move(polished);
  return best;
}

}  // namespace repose::doe
