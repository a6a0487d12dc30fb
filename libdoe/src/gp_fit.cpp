#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <gsl/gsl_multimin.h>

#include "repose/doe/design.h"
#include "repose/doe/gaussian_process.h"

namespace repose::doe {

namespace {

// One hyperparameter searched between bounds on a log scale: an unbounded z maps through a
// logistic onto [ln low, ln high], so the simplex never leaves the bounds and needs no penalty.
struct LogBound {
  double low, high;
  double value(double z) const {
    const double t = 1 / (1 + std::exp(-z));
    return std::exp(std::log(low) + t * (std::log(high) - std::log(low)));
  }
};

struct Search {
  const Matrix& x;
  const std::vector<double>& y;
  std::vector<LogBound> bounds;  // σf², ℓ per factor, then σn² when estimated
  std::optional<double> knownNoise;

  GpHyperparameters at(const gsl_vector* z) const {
    GpHyperparameters h;
    h.signalVariance = bounds[0].value(gsl_vector_get(z, 0));
    const std::size_t k = x.front().size();
    for (std::size_t i = 0; i < k; ++i) h.lengthScales.push_back(bounds[1 + i].value(gsl_vector_get(z, 1 + i)));
    h.noiseVariance = knownNoise ? *knownNoise : bounds[1 + k].value(gsl_vector_get(z, 1 + k));
    return h;
  }
};

double negativeLogLikelihood(const gsl_vector* z, void* params) {
  const auto& s = *static_cast<const Search*>(params);
  try {
    return -GaussianProcess(s.x, s.y, s.at(z)).logLikelihood();
  } catch (const std::runtime_error&) {
    // A covariance that cannot be factored is no candidate; the simplex turns away from it.
    return std::numeric_limits<double>::max();
  }
}

struct Minimum {
  std::vector<double> z;
  double value = std::numeric_limits<double>::max();
};

Minimum minimiseFrom(Search& search, const std::vector<double>& start) {
  const std::size_t n = start.size();
  gsl_vector* z = gsl_vector_alloc(n);
  gsl_vector* step = gsl_vector_alloc(n);
  for (std::size_t i = 0; i < n; ++i) {
    gsl_vector_set(z, i, start[i]);
    gsl_vector_set(step, i, 1.0);
  }
  gsl_multimin_function f{&negativeLogLikelihood, n, &search};
  gsl_multimin_fminimizer* m = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, n);
  gsl_multimin_fminimizer_set(m, &f, z, step);
  for (int iteration = 0; iteration < 2000; ++iteration) {
    if (gsl_multimin_fminimizer_iterate(m) != GSL_SUCCESS) break;
    if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(m), 1e-6) == GSL_SUCCESS) break;
  }
  Minimum out;
  out.value = gsl_multimin_fminimizer_minimum(m);
  const gsl_vector* best = gsl_multimin_fminimizer_x(m);
  for (std::size_t i = 0; i < n; ++i) out.z.push_back(gsl_vector_get(best, i));
  gsl_multimin_fminimizer_free(m);
  gsl_vector_free(step);
  gsl_vector_free(z);
  return out;
}

}  // namespace

GaussianProcess GaussianProcess::fit(Matrix x, std::vector<double> y, const GpFitOptions& options) {
  if (x.size() < 2) throw std::invalid_argument("Gaussian process fit: needs at least 2 runs");
  if (x.size() != y.size())
    throw std::invalid_argument("Gaussian process fit: " + std::to_string(x.size()) + " runs but " +
                                std::to_string(y.size()) + " responses");
  if (x.front().empty()) throw std::invalid_argument("Gaussian process fit: the runs have no factor values");
  double mean = 0;
  for (const double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double variance = 0;
  for (const double v : y) variance += (v - mean) * (v - mean);
  variance /= static_cast<double>(y.size() - 1);
  if (!(variance > 0))
    throw std::invalid_argument("Gaussian process fit: all " + std::to_string(y.size()) +
                                " responses are equal (nothing to model)");
  if (!(options.minLengthScale > 0) || !(options.maxLengthScale > options.minLengthScale))
    throw std::invalid_argument("Gaussian process fit: length-scale bounds must satisfy 0 < min < max");
  if (options.noiseVariance && (!(*options.noiseVariance >= 0) || !std::isfinite(*options.noiseVariance)))
    throw std::invalid_argument("Gaussian process fit: a known noise variance must be >= 0 and finite");

  // The bounds scale with the responses' variance, so that the fit reads the same in degrees or
  // radians: the signal between 1/1000 and 100 times it, an estimated noise up to twice it.
  Search search{x, y, {{1e-3 * variance, 1e2 * variance}}, options.noiseVariance};
  const std::size_t k = x.front().size();
  for (std::size_t i = 0; i < k; ++i) search.bounds.push_back({options.minLengthScale, options.maxLengthScale});
  if (!options.noiseVariance) search.bounds.push_back({1e-6 * variance, 2 * variance});
  const std::size_t dims = search.bounds.size();

  std::vector<std::vector<double>> starts{std::vector<double>(dims, 0.0)};
  if (options.restarts > 0) {
    const Matrix spread = latinHypercube(std::max<std::size_t>(options.restarts, 2), dims, options.seed);
    for (std::size_t r = 0; r < options.restarts; ++r) {
      std::vector<double> z;
      for (const double c : spread[r]) z.push_back(2.5 * c);  // logistic 0.08–0.92 of each log range
      starts.push_back(std::move(z));
    }
  }
  Minimum best;
  for (const auto& start : starts) {
    Minimum m = minimiseFrom(search, start);
    if (m.value < best.value) best = std::move(m);
  }
  if (!(best.value < std::numeric_limits<double>::max()))
    throw std::runtime_error("Gaussian process fit: no hyperparameters give a factorable covariance");
  gsl_vector* z = gsl_vector_alloc(dims);
  for (std::size_t i = 0; i < dims; ++i) gsl_vector_set(z, i, best.z[i]);
  GpHyperparameters h = search.at(z);
  gsl_vector_free(z);
  return {std::move(x), std::move(y), std::move(h)};
}

}  // namespace repose::doe
