// The standard errors and intervals of a prediction, against a straight line worked by hand:
// x = −1, −0.5, 0, 0.5, 1 and y = 1.0, 1.9, 3.2, 3.8, 5.1 give x̄ = 0, Sxx = 2.5, Σxy = 5.05,
// b = 2.02, a = ȳ = 3, residuals 0.02, −0.09, 0.2, −0.21, 0.08, SSE = 0.099 on 3 df, MSE = 0.033.
// At x₀ = 0.8: ŷ = 4.616, SE(ŷ)² = MSE (1/n + (x₀ − x̄)²/Sxx) = MSE · 0.456, and a new run's
// SE² = MSE + SE(ŷ)²; t(0.975, 3) = 3.182446305284263.
#include <cmath>
#include <stdexcept>

#include <doctest/doctest.h>

#include "repose/doe/analysis.h"
#include "repose/doe/prediction.h"

using namespace repose;

namespace {

const doe::Matrix kX{{-1}, {-0.5}, {0}, {0.5}, {1}};
const std::vector<double> kY{1.0, 1.9, 3.2, 3.8, 5.1};
constexpr double kMse = 0.099 / 3;
constexpr double kT = 3.182446305284263;

doe::Analysis line(double low, double high) {
  return doe::analyze(kX, kY, {{"x", low, high}}, doe::ModelTerms::linear({"x"}));
}

}  // namespace

TEST_CASE("prediction: standard errors and intervals of a straight line as worked by hand") {
  // The coding of the factor (its box) must not change anything: ±1 on the runs' range, and a
  // box twice as wide and off centre.
  for (const auto& a : {line(-1, 1), line(-3, 1)}) {
    const auto p = doe::predictWithIntervals(a, {0.8});
    CHECK(p.mean == doctest::Approx(4.616).epsilon(1e-12));
    CHECK(p.df == 3);
    CHECK(p.seMean == doctest::Approx(std::sqrt(kMse * 0.456)).epsilon(1e-12));
    CHECK(p.sePrediction == doctest::Approx(std::sqrt(kMse * 1.456)).epsilon(1e-12));
    CHECK(p.ciLow == doctest::Approx(4.616 - kT * std::sqrt(kMse * 0.456)).epsilon(1e-9));
    CHECK(p.ciHigh == doctest::Approx(4.616 + kT * std::sqrt(kMse * 0.456)).epsilon(1e-9));
    CHECK(p.piLow == doctest::Approx(4.616 - kT * std::sqrt(kMse * 1.456)).epsilon(1e-9));
    CHECK(p.piHigh == doctest::Approx(4.616 + kT * std::sqrt(kMse * 1.456)).epsilon(1e-9));
    // At the centroid the mean's SE is MSE/n; the mean of 4 new runs has MSE/4 + SE(ŷ)².
    CHECK(doe::predictWithIntervals(a, {0}).seMean == doctest::Approx(std::sqrt(kMse / 5)).epsilon(1e-12));
    const auto four = doe::predictWithIntervals(a, {0.8}, 0.95, 4);
    CHECK(four.sePrediction == doctest::Approx(std::sqrt(kMse / 4 + kMse * 0.456)).epsilon(1e-12));
    // A 90 % interval with t(0.95, 3) = 2.353363434801823.
    const auto ninety = doe::predictWithIntervals(a, {0.8}, 0.90);
    CHECK(ninety.ciHigh - ninety.mean == doctest::Approx(2.353363434801823 * p.seMean).epsilon(1e-9));
  }
}

TEST_CASE("prediction: a wrong point, confidence or count is refused, and a saturated fit has no interval") {
  const auto a = line(-1, 1);
  CHECK_THROWS_AS(doe::predictWithIntervals(a, {0.1, 0.2}), std::invalid_argument);
  CHECK_THROWS_AS(doe::predictWithIntervals(a, {0.1}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(doe::predictWithIntervals(a, {0.1}, 0.95, 0), std::invalid_argument);
  const auto saturated = doe::analyze({{-1}, {1}}, {1.0, 3.0}, {{"x", -1, 1}}, doe::ModelTerms::linear({"x"}));
  const auto p = doe::predictWithIntervals(saturated, {0.5});
  CHECK(p.mean == doctest::Approx(2.5));
  CHECK(p.df == 0);
  CHECK(std::isnan(p.seMean));
  CHECK(std::isnan(p.piLow));
}
