#pragma once

#include <array>
#include <cstddef>
#include <vector>

// The statistics `repose material` reports, in one place. Every function here is a thin call
// into libdoe's statistics (repose/doe/stats*.h, outliers.h); this file is the seam between the
// material tests and that library, and fixes the choices the paper leaves to SPSS (box-plot
// hinges, the Mahalanobis cut-off).
namespace repose::cli {

/// Summary of one measured quantity, as in the paper's Tables 2–5.
struct SampleSummary {
  /// Number of values after outlier removal.
  std::size_t n = 0;
  double mean = 0;
  /// Sample standard deviation (n − 1 denominator).
  double sd = 0;
  double min = 0;
  double max = 0;
  /// Shapiro–Wilk p value (Royston 1995); NaN when n < 3 or unavailable.
  double shapiroWilkP = 0;
};

/// n, mean, sample SD, min, max and the Shapiro–Wilk p of `values` (n ≥ 1).
SampleSummary summarize(const std::vector<double>& values);

/// Kolmogorov–Smirnov test against the normal distribution fitted to the sample (Lilliefors'
/// correction), p value; NaN when n < 5 or unavailable.
double lillieforsP(const std::vector<double>& values);

/// Indices (0-based, ascending) of the values outside the box-plot fences
/// [Q1 − 1.5 IQR, Q3 + 1.5 IQR], Q1 and Q3 being Tukey's hinges (as SPSS's box plot).
std::vector<std::size_t> boxPlotOutliers(const std::vector<double>& values);

/// Indices (0-based, ascending) of the multivariate outliers among paired observations: squared
/// Mahalanobis distance from the sample mean above χ²₂(0.999) = 13.82. None for n ≤ 3 or a
/// singular covariance.
std::vector<std::size_t> mahalanobisOutliers(const std::vector<std::array<double, 2>>& points);

}  // namespace repose::cli
