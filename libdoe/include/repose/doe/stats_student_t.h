#pragma once

#include <array>
#include <span>

#include "repose/doe/stats_describe.h"

namespace repose::doe {

struct TTestOptions {
  double mu = 0;             ///< hypothesised mean (one sample) or mean difference (two samples)
  double confidence = 0.95;  ///< level of the confidence interval, in (0, 1)
  double alpha = 0.05;       ///< significance level of the critical values, in (0, 1)
  /// Welch only: round Satterthwaite's df to the nearest integer before computing p, the critical
  /// values and the interval, as Excel's "t-Test: Two-Sample Assuming Unequal Variances" does
  /// (Table 16: df 4.09 → 4). The unrounded df stays in TTest::dfSatterthwaite.
  bool excelRoundedDf = false;
};

enum class TTestKind { Welch, Pooled, Paired, OneSample };

/// Result of a t-test, as R's t.test and Excel's ToolPak t-tests.
struct TTest {
  TTestKind kind = TTestKind::Welch;
  double t = 0;                 ///< statistic (estimate − mu) / standardError
  double df = 0;                ///< degrees of freedom used for p, critical values and interval
  double dfSatterthwaite = 0;   ///< Welch's unrounded df (equals df for the other kinds)
  double estimate = 0;          ///< mean (one sample), mean of differences (paired), x̄ − ȳ (two samples)
  double mu = 0;                ///< hypothesised value
  double standardError = 0;     ///< of the estimate
  double pTwoSided = 0;         ///< P(|T| >= |t|)
  double pLess = 0;             ///< P(T <= t)
  double pGreater = 0;          ///< P(T >= t)
  double pOneSided = 0;         ///< min(pLess, pGreater): Excel's "P(T<=t) one-tail"
  double criticalTwoSided = 0;  ///< t_{1 − alpha/2, df}: Excel's "t Critical two-tail"
  double criticalOneSided = 0;  ///< t_{1 − alpha, df}: Excel's "t Critical one-tail"
  std::array<double, 2> confidenceInterval{};  ///< two-sided, for the estimate, at `confidence`
  double confidence = 0.95;
  double alpha = 0.05;
};

/// Welch's unequal-variance test with Satterthwaite's df. Each sample needs n >= 2.
TTest welchTTest(const SampleSummary& x, const SampleSummary& y, const TTestOptions& options = {});
TTest welchTTest(std::span<const double> x, std::span<const double> y, const TTestOptions& options = {});
/// Student's pooled-variance test, df = n_x + n_y − 2 (>= 1).
TTest pooledTTest(const SampleSummary& x, const SampleSummary& y, const TTestOptions& options = {});
TTest pooledTTest(std::span<const double> x, std::span<const double> y, const TTestOptions& options = {});
/// One-sample test of the mean against options.mu, df = n − 1 (n >= 2).
TTest oneSampleTTest(const SampleSummary& x, const TTestOptions& options = {});
TTest oneSampleTTest(std::span<const double> x, const TTestOptions& options = {});
/// Paired test: the one-sample test on x_i − y_i; x and y must have the same length (>= 2).
TTest pairedTTest(std::span<const double> x, std::span<const double> y, const TTestOptions& options = {});

}  // namespace repose::doe
