#pragma once

#include <cstddef>
#include <span>

namespace repose::doe {

/// Size, mean and variance of one sample: all that the F- and t-tests need, so that tests can be
/// run from published summary statistics (the paper's Tables 15 and 16).
struct SampleSummary {
  std::size_t n = 0;    ///< number of observations
  double mean = 0;      ///< arithmetic mean [unit of the data]
  double variance = 0;  ///< sample variance, n − 1 in the denominator [unit²], >= 0
};

/// Summary of a sample (two-pass mean and variance). Throws std::invalid_argument if the sample
/// is empty or holds a NaN or infinite value.
SampleSummary summarize(std::span<const double> x);

/// Sample quantile definitions of Hyndman & Fan (1996), numbered as R's quantile(type = 1..9).
/// R7 (R's and Excel QUARTILE.INC's default) interpolates between order statistics at
/// h = (n − 1) p + 1; R6 (Minitab, SPSS) at h = (n + 1) p.
enum class QuantileType { R1 = 1, R2, R3, R4, R5, R6, R7, R8, R9 };

/// The p-quantile (0 <= p <= 1) of a sample, as R's quantile(x, p, type). Throws
/// std::invalid_argument for an empty sample, a non-finite value or p outside [0, 1].
double quantile(std::span<const double> x, double p, QuantileType type = QuantileType::R7);

/// Tukey's five-number summary (R's fivenum): minimum, lower hinge, median, upper hinge, maximum.
/// The hinges are medians of the lower and upper halves (the median counted in both when n is odd).
struct FiveNumber {
  double min = 0;
  double lowerHinge = 0;
  double median = 0;
  double upperHinge = 0;
  double max = 0;
};
FiveNumber fiveNumber(std::span<const double> x);

/// Descriptive statistics of one sample. Quartiles follow `quantileType` (R7 unless chosen).
struct Description {
  std::size_t n = 0;                             ///< number of values
  double mean = 0;                               ///< arithmetic mean [unit]
  double variance = 0;                           ///< sample variance (n − 1) [unit²]; NaN when n = 1
  double sd = 0;                                 ///< sample standard deviation [unit]; NaN when n = 1
  double min = 0;                                ///< smallest value [unit]
  double max = 0;                                ///< largest value [unit]
  double q1 = 0;                                 ///< first quartile [unit]
  double median = 0;                             ///< second quartile [unit]
  double q3 = 0;                                 ///< third quartile [unit]
  double iqr = 0;                                ///< q3 − q1 [unit]
  double cv = 0;                                 ///< coefficient of variation sd / |mean| (a fraction; NaN if mean = 0)
  QuantileType quantileType = QuantileType::R7;  ///< how q1, median, q3 were computed
};
/// Throws std::invalid_argument for an empty sample or a non-finite value.
Description describe(std::span<const double> x, QuantileType quantileType = QuantileType::R7);

}  // namespace repose::doe
