#pragma once

#include <cstddef>
#include <span>

// Tests of normality with estimated mean and standard deviation. Each throws
// std::invalid_argument for too few values, a NaN or infinite value, or constant data.
namespace repose::doe {

/// Shapiro–Wilk W and its p-value by Royston's approximation (Royston 1992, 1995: algorithm AS R94),
/// as R's shapiro.test. Needs 3 <= n <= 5000; p is exact for n = 3.
struct ShapiroWilk {
  std::size_t n = 0;  ///< sample size
  double W = 0;       ///< statistic, in (0, 1]; small W = evidence against normality
  double p = 0;       ///< p-value
};
ShapiroWilk shapiroWilk(std::span<const double> x);

/// Lilliefors' Kolmogorov–Smirnov test for normality (mean and SD estimated), as R's
/// nortest::lillie.test: D = max |F_n − Φ((x − x̄)/s)|, p from Dallal & Wilkinson's (1986)
/// approximation, Stephens' (1974) modified statistic above p = 0.1. Needs n >= 5.
struct Lilliefors {
  std::size_t n = 0;  ///< sample size
  double D = 0;       ///< statistic
  double p = 0;       ///< p-value
};
Lilliefors lilliefors(std::span<const double> x);

/// Anderson–Darling test for normality (mean and SD estimated), as R's nortest::ad.test:
/// A² statistic, p from Stephens' (1986) table for the modified A*² = A² (1 + 0.75/n + 2.25/n²)
/// (D'Agostino & Stephens 1986, Table 4.9). Needs n >= 8.
struct AndersonDarling {
  std::size_t n = 0;     ///< sample size
  double A = 0;          ///< statistic A²
  double AModified = 0;  ///< A*² used for the p-value
  double p = 0;          ///< p-value
};
AndersonDarling andersonDarling(std::span<const double> x);

}  // namespace repose::doe
