// The level-set tools on stand-ins whose level set is known: the probability and the band as
// their formulas, the batch going where the target is crossed rather than where the response
// is largest, and the band covering the true level set of a noisy function at its nominal rate.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdint>
#include <random>
#include <stdexcept>

#include <doctest/doctest.h>

#include "repose/doe/design.h"
#include "repose/doe/gaussian_process.h"
#include "repose/doe/level_set.h"

using namespace repose;

namespace {

doe::LevelSetTarget target(double value, double tolerance, double se = 0) {
  doe::LevelSetTarget t;
  t.value = value;
  t.tolerance = tolerance;
  t.standardError = se;
  return t;
}

doe::Matrix grid1d(std::size_t n) {
  doe::Matrix g;
  for (std::size_t i = 0; i < n; ++i) g.push_back({-1 + 2 * static_cast<double>(i) / static_cast<double>(n - 1)});
  return g;
}

// A standard normal draw written out (Box–Muller on mt19937_64's bits), the same on every platform.
double normal(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

// The stand-in: an angle of two coded frictions, 20° at the centre, rising with both.
double response(const std::vector<double>& x) {
  return 20 + 4 * x[0] + 3 * x[1] - 1.5 * x[0] * x[0] + x[0] * x[1];
}

// Points of the true level set response = value: for each x₂ on a grid, the roots in x₁ of
// −1.5 x₁² + (4 + x₂) x₁ + (20 − value + 3 x₂) = 0 that lie in [−1, 1].
doe::Matrix trueLevelSet(double value, std::size_t n) {
  doe::Matrix points;
  for (std::size_t i = 0; i < n; ++i) {
    const double x2 = -1 + 2 * static_cast<double>(i) / static_cast<double>(n - 1);
    const double a = -1.5, b = 4 + x2, c = 20 - value + 3 * x2;
    const double d = b * b - 4 * a * c;
    if (d < 0) continue;
    for (const double x1 : {(-b + std::sqrt(d)) / (2 * a), (-b - std::sqrt(d)) / (2 * a)})
      if (x1 >= -1 && x1 <= 1) points.push_back({x1, x2});
  }
  return points;
}

}  // namespace

TEST_CASE("level set: the probability within the tolerance and the band as their formulas") {
  const auto t = target(20.0, 0.4, 0.3);
  // Mean on the target, SD equal to the tolerance: Φ(1) − Φ(−1).
  CHECK(doe::probabilityWithinTolerance({20.0, 0.4, 1.0}, t) == doctest::Approx(0.682689492137).epsilon(1e-9));
  CHECK(doe::probabilityWithinTolerance({20.3, 0.0, 1.0}, t) == 1.0);
  CHECK(doe::probabilityWithinTolerance({20.5, 0.0, 1.0}, t) == 0.0);
  // The band's half-width is 1.96 √(0.4² + 0.3²) = 1.96 · 0.5.
  const double half = 1.959963984540054 * 0.5;
  CHECK(doe::inBand({20.0 + half - 1e-9, 0.4, 1.0}, t));
  CHECK(doe::inBand({20.0 - half + 1e-9, 0.4, 1.0}, t));
  CHECK_FALSE(doe::inBand({20.0 + half + 1e-9, 0.4, 1.0}, t));
  CHECK_THROWS_WITH_AS(doe::probabilityWithinTolerance({20, 1, 1}, target(20, 0)), doctest::Contains("tolerance"),
                       std::invalid_argument);
  auto badConfidence = t;
  badConfidence.confidence = 1;
  CHECK_THROWS_WITH_AS(doe::inBand({20, 1, 1}, badConfidence), doctest::Contains("confidence"), std::invalid_argument);
}

TEST_CASE("level set: a batch goes where the response crosses the target, not where it is largest") {
  // y = 20 + 4x, run with gaps around x = −0.4 (y = 18.4) and x = 0.4 (y = 21.6).
  const doe::Matrix x{{-1}, {-0.75}, {-0.1}, {0.1}, {0.75}, {1}};
  std::vector<double> y;
  for (const auto& r : x) y.push_back(20 + 4 * r[0]);
  doe::GpHyperparameters h;
  h.signalVariance = 16;
  h.lengthScales = {0.8};
  h.noiseVariance = 0.25;
  const doe::GaussianProcess gp(x, y, h);
  const doe::Matrix candidates = grid1d(201);
  for (const double crossing : {-0.4, 0.4}) {
    CAPTURE(crossing);
    const auto picks = doe::levelSetBatch(gp, candidates, target(20 + 4 * crossing, 0.4), 3);
    REQUIRE(picks.size() == 3);
    CHECK(std::abs(candidates[picks[0]][0] - crossing) < 0.15);
    // Distinct picks, all in the gap the target is crossed in: none goes to the other gap,
    // nor to the ends where the response is largest or smallest.
    CHECK(picks[0] != picks[1]);
    CHECK(picks[1] != picks[2]);
    CHECK(picks[0] != picks[2]);
    for (const auto i : picks) CHECK(std::abs(candidates[i][0] - crossing) < 0.35);
  }
  CHECK_THROWS_AS(doe::levelSetBatch(gp, candidates, target(21, 0.4), 0), std::invalid_argument);
  CHECK_THROWS_AS(doe::levelSetBatch(gp, grid1d(2), target(21, 0.4), 3), std::invalid_argument);
  CHECK_THROWS_AS(doe::levelSetBatch(gp, {{0.0, 1.0}}, target(21, 0.4), 1), std::invalid_argument);
}

TEST_CASE("level set: the setting nearest the target lies on it where the runs are dense") {
  doe::Matrix x;
  std::vector<double> y;
  for (int i = 0; i < 15; ++i) {
    const double v = -1 + 2 * i / 14.0;
    x.push_back({v});
    y.push_back(20 + 4 * v);
  }
  doe::GpHyperparameters h;
  h.signalVariance = 16;
  h.lengthScales = {1.0};
  h.noiseVariance = 1e-4;
  const doe::GaussianProcess gp(x, y, h);
  const auto choice = doe::settingNearestTarget(gp, grid1d(21), target(21.0, 0.4));
  CHECK(choice.point[0] == doctest::Approx(0.25).epsilon(1e-3));
  CHECK(choice.probability > 0.99);
  CHECK(std::abs(choice.prediction.mean - 21.0) < 0.01);
  // On the target, what is left of the expected squared error is the surrogate's own variance.
  CHECK(choice.expectedSquaredError ==
        doctest::Approx(choice.prediction.sdMean * choice.prediction.sdMean).epsilon(0.01));
}

TEST_CASE("level set: the 95 % band covers the true level set of a noisy stand-in at its nominal rate") {
  // 200 calibrations of the stand-in, each from its own noise (SD 1°, a heap's scatter): 16 runs
  // of a Latin hypercube plus 4 replicate fills at each of two points, the noise taken from
  // those replicates (6 df) and the rest fitted by maximum likelihood. The fraction of true
  // level-set points inside the band should be its confidence, 95 %. Measured over other noise
  // seeds it is 0.92–0.95 (mean 0.94): a little under, because the band plugs in estimated
  // hyperparameters; with the noise from one group of 4 (3 df) it falls to 0.93, with the true
  // noise it is 0.97 (docs/SEQUENTIAL.md). Hence 0.92–0.98 here.
  const double value = 21.0;
  const doe::Matrix truth = trueLevelSet(value, 61);
  REQUIRE(truth.size() > 30);
  std::mt19937_64 rng(20261222);
  std::size_t covered = 0, total = 0;
  for (int trial = 0; trial < 200; ++trial) {
    doe::Matrix x = doe::latinHypercube(16, 2, 100 + static_cast<std::uint64_t>(trial));
    for (int r = 0; r < 4; ++r) x.push_back({0.0, 0.0});
    for (int r = 0; r < 4; ++r) x.push_back({0.5, 0.5});
    std::vector<double> y;
    for (const auto& row : x) y.push_back(response(row) + normal(rng));
    doe::GpFitOptions options;
    options.noiseVariance = doe::pooledReplicateVariance(x, y).variance;
    const auto gp = doe::GaussianProcess::fit(x, y, options);
    for (const auto& p : truth) {
      covered += doe::inBand(gp.predict(p), target(value, 0.4)) ? 1 : 0;
      ++total;
    }
  }
  const double coverage = static_cast<double>(covered) / static_cast<double>(total);
  MESSAGE("band coverage of the true level set: " << coverage);
  CHECK(coverage > 0.92);
  CHECK(coverage < 0.98);
}
