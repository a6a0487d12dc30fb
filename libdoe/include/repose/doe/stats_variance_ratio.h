#pragma once

#include <array>
#include <span>

#include "repose/doe/stats_describe.h"

namespace repose::doe {

struct VarianceFTestOptions {
  double ratio = 1;          ///< hypothesised ratio of the variances σx²/σy², > 0
  double confidence = 0.95;  ///< level of the confidence interval for the ratio, in (0, 1)
  double alpha = 0.05;       ///< significance level of the critical values, in (0, 1)
};

/// F-test of two variances, as R's var.test and Excel's F.TEST / F.INV / "F-Test Two-Sample for
/// Variances": F = (s_x² / s_y²) / ratio with (n_x − 1, n_y − 1) degrees of freedom.
struct VarianceFTest {
  double F = 0;              ///< statistic
  double df1 = 0;            ///< numerator degrees of freedom, n_x − 1
  double df2 = 0;            ///< denominator degrees of freedom, n_y − 1
  double varianceRatio = 0;  ///< estimate s_x² / s_y²
  double pLower = 0;         ///< P(F' <= F), alternative "less"
  double pUpper = 0;         ///< P(F' >= F), alternative "greater"
  double pTwoSided = 0;      ///< 2 min(pLower, pUpper), R's var.test and Excel's F.TEST
  /// Excel ToolPak's one-tail P: pLower when F < 1, else pUpper (Table 15's "P(F <= f) one-tailed").
  double pOneSidedExcel = 0;
  /// Excel ToolPak's one-tail critical value: F.INV(alpha) when F < 1, else F.INV.RT(alpha).
  double criticalOneSidedExcel = 0;
  double criticalLower = 0;                    ///< F.INV(alpha, df1, df2), lower-tail critical value
  double criticalUpper = 0;                    ///< F.INV.RT(alpha, df1, df2), upper-tail critical value
  double criticalTwoSidedLower = 0;            ///< F.INV(alpha/2, df1, df2)
  double criticalTwoSidedUpper = 0;            ///< F.INV.RT(alpha/2, df1, df2)
  std::array<double, 2> confidenceInterval{};  ///< for σx²/σy² at `confidence`
  double confidence = 0.95;
  double alpha = 0.05;
};

/// From summary statistics; each sample needs n >= 2; s_y² must be > 0. Throws
/// std::invalid_argument otherwise.
VarianceFTest varianceFTest(const SampleSummary& x, const SampleSummary& y, const VarianceFTestOptions& options = {});
/// From the samples; throws also for a NaN or infinite value.
VarianceFTest varianceFTest(std::span<const double> x, std::span<const double> y,
                            const VarianceFTestOptions& options = {});

}  // namespace repose::doe
