// The Gaussian-process surrogate against what can be worked by hand: one run, noise-free
// interpolation, the Matérn 5/2 formula, the joint covariance agreeing with point predictions,
// pooled replicate noise, and the maximum-likelihood fit being a maximum and reproducible.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <doctest/doctest.h>

#include "repose/doe/design.h"
#include "repose/doe/gaussian_process.h"

using namespace repose;

namespace {

doe::GpHyperparameters hyper(double signal, std::vector<double> lengths, double noise) {
  doe::GpHyperparameters h;
  h.signalVariance = signal;
  h.lengthScales = std::move(lengths);
  h.noiseVariance = noise;
  return h;
}

// A smooth response of two factors, like a repose angle rising with both frictions.
double response(const std::vector<double>& x) {
  return 20 + 4 * x[0] + 3 * x[1] - 1.5 * x[0] * x[0] + x[0] * x[1];
}

}  // namespace

TEST_CASE("gaussian process: the Matérn 5/2 covariance as its formula") {
  const auto h = hyper(2.0, {0.5, 2.0}, 0);
  CHECK(doe::maternCovariance({0.3, -0.2}, {0.3, -0.2}, h) == doctest::Approx(2.0));
  // r² = (0.4/0.5)² + (1/2)² = 0.89
  const double r = std::sqrt(0.89), s = std::sqrt(5.0) * r;
  CHECK(doe::maternCovariance({0.1, 0.0}, {0.5, 1.0}, h) ==
        doctest::Approx(2.0 * (1 + s + 5 * 0.89 / 3) * std::exp(-s)).epsilon(1e-14));
  CHECK_THROWS_AS(doe::maternCovariance({0.1}, {0.5, 1.0}, h), std::invalid_argument);
}

TEST_CASE("gaussian process: one run, worked by hand") {
  // With one run y₁ the GLS mean is y₁ and the posterior mean is y₁ everywhere; the latent
  // variance is σf² − k²/v + (1 − k/v)² v with v = σf² + σn² (+ the jitter).
  const auto h = hyper(4.0, {1.0}, 1.0);
  const doe::GaussianProcess gp({{0.0}}, {21.5}, h);
  CHECK(gp.constantMean() == doctest::Approx(21.5));
  const double v = 4.0 + 1.0 + 4e-10;
  for (const double x : {0.0, 0.4, 3.0}) {
    const double k = doe::maternCovariance({x}, {0.0}, h);
    const auto p = gp.predict({x});
    CHECK(p.mean == doctest::Approx(21.5));
    const double variance = 4.0 - k * k / v + (1 - k / v) * (1 - k / v) * v;
    CHECK(p.sdMean == doctest::Approx(std::sqrt(variance)).epsilon(1e-9));
    CHECK(p.sdRun == doctest::Approx(std::sqrt(variance + 1.0)).epsilon(1e-9));
  }
  // ln N(y₁; y₁, v) = −½ ln(2π v)
  CHECK(gp.logLikelihood() == doctest::Approx(-0.5 * std::log(2 * std::numbers::pi * v)).epsilon(1e-12));
}

TEST_CASE("gaussian process: without noise it interpolates its runs, with noise it smooths them") {
  const doe::Matrix x = doe::latinHypercube(12, 2, 7);
  std::vector<double> y;
  for (const auto& row : x) y.push_back(response(row));
  const doe::GaussianProcess exact(x, y, hyper(10.0, {1.0, 1.0}, 0));
  const doe::GaussianProcess noisy(x, y, hyper(10.0, {1.0, 1.0}, 1.0));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto p = exact.predict(x[i]);
    CHECK(p.mean == doctest::Approx(y[i]).epsilon(1e-6));
    CHECK(p.sdMean < 1e-3);
    CHECK(noisy.predict(x[i]).sdMean > 0.1);
  }
  // Between the runs the noise-free surrogate is close to the smooth response it came from.
  CHECK(exact.predict({0.1, -0.3}).mean == doctest::Approx(response({0.1, -0.3})).epsilon(0.01));
}

TEST_CASE("gaussian process: the joint posterior agrees with the point predictions") {
  const doe::Matrix x = doe::latinHypercube(9, 2, 3);
  std::vector<double> y;
  for (const auto& row : x) y.push_back(response(row));
  const doe::GaussianProcess gp(x, y, hyper(5.0, {0.7, 1.3}, 0.3));
  const doe::Matrix points{{0.2, 0.2}, {-0.9, 0.5}, {0.95, -0.95}};
  const auto joint = gp.joint(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto p = gp.predict(points[i]);
    const auto k = static_cast<Eigen::Index>(i);
    CHECK(joint.mean(k) == doctest::Approx(p.mean).epsilon(1e-10));
    CHECK(std::sqrt(joint.covariance(k, k)) == doctest::Approx(p.sdMean).epsilon(1e-8));
  }
  // Conditioning on one more run at the first point shrinks its variance by cov²/(var + σn²)
  // and moves nothing when the run's value is the posterior mean.
  const auto more = gp.withRun(points[0], joint.mean(0));
  const double c01 = joint.covariance(0, 1), v0 = joint.covariance(0, 0);
  const double expected = joint.covariance(1, 1) - c01 * c01 / (v0 + 0.3);
  CHECK(more.predict(points[1]).sdMean == doctest::Approx(std::sqrt(expected)).epsilon(1e-6));
  CHECK(more.predict(points[1]).mean == doctest::Approx(joint.mean(1)).epsilon(1e-9));
}

TEST_CASE("gaussian process: pooled noise of replicate fills") {
  // Two groups: {1, 3} (SS 2) and {5, 6, 7} (SS 2), 1 + 2 df → 4/3; the single run adds nothing.
  const doe::Matrix x{{0, 0}, {0, 0}, {1, 0}, {1, 0}, {1, 0}, {-1, 1}};
  const auto noise = doe::pooledReplicateVariance(x, {1, 3, 5, 6, 7, 9});
  CHECK(noise.variance == doctest::Approx(4.0 / 3.0));
  CHECK(noise.df == 3);
  CHECK(noise.groups == 2);
  CHECK_THROWS_WITH_AS(doe::pooledReplicateVariance({{0}, {1}}, {1, 2}),
                       doctest::Contains("at least 2 replicate fills"), std::invalid_argument);
  CHECK_THROWS_AS(doe::pooledReplicateVariance({{0}, {0}}, {1}), std::invalid_argument);
}

TEST_CASE("gaussian process: the maximum-likelihood fit is a maximum, reproducible from its seed") {
  const doe::Matrix x = doe::latinHypercube(20, 2, 11);
  std::vector<double> y;
  // Deterministic scatter of SD ~1 about the response, as heaps scatter about their mean.
  for (std::size_t i = 0; i < x.size(); ++i) y.push_back(response(x[i]) + std::sin(37.0 * static_cast<double>(i)));
  doe::GpFitOptions options;
  options.seed = 5;
  const auto gp = doe::GaussianProcess::fit(x, y, options);
  const auto again = doe::GaussianProcess::fit(x, y, options);
  const auto& h = gp.hyperparameters();
  CHECK(again.hyperparameters().signalVariance == h.signalVariance);
  CHECK(again.hyperparameters().lengthScales == h.lengthScales);
  CHECK(again.hyperparameters().noiseVariance == h.noiseVariance);
  // Moving any hyperparameter by 10 % either way lowers the likelihood.
  auto perturbed = [&](int which, double factor) {
    auto p = h;
    if (which == 0) p.signalVariance *= factor;
    if (which == 1) p.lengthScales[0] *= factor;
    if (which == 2) p.lengthScales[1] *= factor;
    if (which == 3) p.noiseVariance *= factor;
    return doe::GaussianProcess(x, y, p).logLikelihood();
  };
  for (int which = 0; which < 4; ++which)
    for (const double factor : {0.9, 1.1}) CHECK(perturbed(which, factor) < gp.logLikelihood());
  // The scatter written in is about sin's RMS, 0.71 (variance 0.5); the fit finds a noise near it.
  CHECK(std::sqrt(h.noiseVariance) > 0.4);
  CHECK(std::sqrt(h.noiseVariance) < 1.1);
  // A known noise is kept as given.
  options.noiseVariance = 0.5;
  CHECK(doe::GaussianProcess::fit(x, y, options).hyperparameters().noiseVariance == 0.5);
}

TEST_CASE("gaussian process: bad input is refused, saying what is wrong") {
  const auto h = hyper(1.0, {1.0}, 0.1);
  CHECK_THROWS_WITH_AS(doe::GaussianProcess({}, {}, h), doctest::Contains("no runs"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::GaussianProcess({{0.0}, {1.0}}, {1.0}, h), doctest::Contains("2 runs but 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::GaussianProcess({{0.0, 1.0}}, {1.0}, h), doctest::Contains("not 1"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::GaussianProcess({{0.0}}, {NAN}, h), doctest::Contains("non-finite response"),
                       std::invalid_argument);
  CHECK_THROWS_AS(doe::GaussianProcess({{0.0}}, {1.0}, hyper(0.0, {1.0}, 0)), std::invalid_argument);
  CHECK_THROWS_AS(doe::GaussianProcess({{0.0}}, {1.0}, hyper(1.0, {-1.0}, 0)), std::invalid_argument);
  CHECK_THROWS_AS(doe::GaussianProcess({{0.0}}, {1.0}, hyper(1.0, {1.0}, -0.1)), std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::GaussianProcess::fit({{0.0}, {1.0}}, {2.0, 2.0}), doctest::Contains("are equal"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::GaussianProcess::fit({{0.0}}, {2.0}), doctest::Contains("at least 2 runs"),
                       std::invalid_argument);
  const doe::GaussianProcess gp({{0.0}}, {1.0}, h);
  CHECK_THROWS_AS(gp.predict({0.0, 1.0}), std::invalid_argument);
}
