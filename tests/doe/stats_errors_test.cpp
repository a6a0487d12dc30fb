// Bad input to the statistical tests: one clear std::invalid_argument each, asserted word for word.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>

#include "repose/doe/stats.h"

using namespace repose;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}

TEST_CASE("stats errors: too few values name the test and the count") {
  const std::vector<double> two{1, 2};
  CHECK_THROWS_WITH_AS(doe::shapiroWilk(two), "Shapiro-Wilk test needs at least 3 values, got 2",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::lilliefors(std::vector<double>{1, 2, 3, 4}),
                       "Lilliefors test needs at least 5 values, got 4", std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::andersonDarling(std::vector<double>{1, 2, 3, 4, 5, 6, 7}),
                       "Anderson-Darling test needs at least 8 values, got 7", std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::welchTTest(std::vector<double>{1}, two),
                       "Welch t-test (first sample) needs at least 2 values, got 1", std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::oneSampleTTest(std::vector<double>{1}), "one-sample t-test needs at least 2 values, got 1",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::varianceFTest(two, std::vector<double>{3}),
                       "F-test of variances (second sample) needs at least 2 values, got 1", std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::describe(std::vector<double>{}), "descriptive statistics needs at least 1 value, got 0",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::oneWayAnova({{1, 2, 3}}), "one-way ANOVA needs at least 2 groups, got 1",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::pairedTTest(two, std::vector<double>{1, 2, 3}),
                       "paired t-test needs samples of the same length, got 2 and 3", std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::shapiroWilk(std::vector<double>(5001, 1.0)),
                       "Shapiro-Wilk test takes at most 5000 values, got 5001", std::invalid_argument);
}

TEST_CASE("stats errors: constant data are refused where the statistic is undefined") {
  const std::vector<double> c{4.2, 4.2, 4.2, 4.2, 4.2, 4.2, 4.2, 4.2};
  CHECK_THROWS_WITH_AS(doe::shapiroWilk(c), "Shapiro-Wilk test: all 8 values are equal (4.2), the data are constant",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::lilliefors(c), "Lilliefors test: all 8 values are equal (4.2), the data are constant",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::andersonDarling(c),
                       "Anderson-Darling test: all 8 values are equal (4.2), the data are constant",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::oneSampleTTest(c),
                       "one-sample t-test: the data are essentially constant (standard error 0), t is undefined",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::welchTTest(c, c),
                       "Welch t-test: the data are essentially constant (standard error 0), t is undefined",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::varianceFTest(std::vector<double>{1, 2, 3}, c),
                       "F-test of variances: the second sample's variance is 0 (constant data), F is undefined",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::oneWayAnova({{1, 1}, {2, 2}}),
                       "one-way ANOVA: every group is constant (within-group sum of squares 0), F is undefined",
                       std::invalid_argument);
  Eigen::MatrixXd X(5, 2);
  X << 1, 3, 2, 3, 3, 3, 4, 3, 5, 3;
  CHECK_THROWS_WITH_AS(
      doe::mahalanobisOutliers(X),
      "Mahalanobis distance: the covariance matrix is singular (a constant column, or columns that are "
      "linear combinations of each other)",
      std::invalid_argument);
  // Tukey fences and the descriptive statistics are defined for constant data.
  CHECK(doe::tukeyFences(c).outliers.empty());
  CHECK(doe::describe(c).sd == 0);
}

TEST_CASE("stats errors: a NaN or infinite value is named by its position") {
  const std::vector<double> x{1, 2, kNaN, 4, 5, 6, 7, 8};
  CHECK_THROWS_WITH_AS(doe::shapiroWilk(x), "Shapiro-Wilk test: value 3 is NaN, not a number", std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::describe(x), "descriptive statistics: value 3 is NaN, not a number", std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::ksTwoSample(std::vector<double>{1, 2}, x),
                       "two-sample Kolmogorov-Smirnov test (second sample): value 3 is NaN, not a number",
                       std::invalid_argument);
  const std::vector<double> inf{1, std::numeric_limits<double>::infinity(), 3};
  CHECK_THROWS_WITH_AS(doe::quantile(inf, 0.5), "quantile: value 2 is infinite, not a number", std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      doe::ksOneSampleNormal(x, 0, 0),
      "Kolmogorov-Smirnov test: the normal distribution needs a finite mean and sd > 0, got mean 0, sd 0",
      std::invalid_argument);
}

TEST_CASE("stats: descriptive statistics and Tukey fences of a small sample") {
  // Table 14, SH361: mean 19.824, variance 0.03398.
  const std::vector<double> x{19.59, 19.67, 19.96, 19.89, 20.01};
  const auto d = doe::describe(x);
  CHECK(d.n == 5);
  CHECK(d.mean == doctest::Approx(19.824).epsilon(1e-12));
  CHECK(d.variance == doctest::Approx(0.03398).epsilon(1e-9));
  CHECK(d.sd == doctest::Approx(std::sqrt(0.03398)).epsilon(1e-9));
  CHECK(d.min == 19.59);
  CHECK(d.max == 20.01);
  CHECK(d.q1 == doctest::Approx(19.67));  // R7: h = 2
  CHECK(d.median == doctest::Approx(19.89));
  CHECK(d.q3 == doctest::Approx(19.96));
  CHECK(d.cv == doctest::Approx(std::sqrt(0.03398) / 19.824).epsilon(1e-9));
  const auto r6 = doe::describe(x, doe::QuantileType::R6);
  CHECK(r6.q1 == doctest::Approx(19.63));  // R6: h = 1.5
  CHECK(r6.q3 == doctest::Approx(19.985));
  // Outer fences: a value beyond q3 + 3 IQR is "extreme" as well as an outlier.
  const auto f = doe::tukeyFences(std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 30, -40});
  REQUIRE(f.outliers.size() == 2);
  CHECK(f.outliers[0] == 9);
  CHECK(f.outliers[1] == 10);
  REQUIRE(f.extreme.size() == 2);
}
