#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "repose/doe/stats_describe.h"

// Input checks shared by the statistical tests: each failure is one std::invalid_argument whose
// message names the test and says what is wrong, e.g. "Shapiro-Wilk test needs at least 3 values, got 2".
namespace repose::doe::detail {

inline std::string formatValue(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

inline void requireFinite(std::span<const double> x, const std::string& test) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw std::invalid_argument(test + ": value " + std::to_string(i + 1) + " is " +
                                  (std::isnan(x[i]) ? "NaN" : "infinite") + ", not a number");
}

inline void requireSize(std::span<const double> x, std::size_t atLeast, const std::string& test) {
  if (x.size() < atLeast)
    throw std::invalid_argument(test + " needs at least " + std::to_string(atLeast) + " values, got " +
                                std::to_string(x.size()));
}

inline void requireNotConstant(std::span<const double> x, const std::string& test) {
  for (double v : x)
    if (v != x[0]) return;
  throw std::invalid_argument(test + ": all " + std::to_string(x.size()) + " values are equal (" +
                              formatValue(x.empty() ? 0.0 : x[0]) + "), the data are constant");
}

/// Finite, at least `atLeast` values: the usual entry check. Returns a sorted copy.
inline std::vector<double> checkedSorted(std::span<const double> x, std::size_t atLeast, const std::string& test) {
  requireSize(x, atLeast, test);
  requireFinite(x, test);
  std::vector<double> s(x.begin(), x.end());
  std::sort(s.begin(), s.end());
  return s;
}

/// Checked, sorted and standardised z_(i) = (x_(i) − x̄) / s: the entry of the normality tests
/// with estimated parameters (Lilliefors, Anderson–Darling). Refuses constant data.
inline std::vector<double> standardizedSorted(std::span<const double> x, std::size_t atLeast, const std::string& test) {
  auto z = checkedSorted(x, atLeast, test);
  requireNotConstant(z, test);
  const SampleSummary sum = summarize(z);
  const double sd = std::sqrt(sum.variance);
  for (double& v : z) v = (v - sum.mean) / sd;
  return z;
}

inline void requireProbability(double p, const std::string& what, const std::string& test) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument(test + ": " + what + " must be in (0, 1), got " + formatValue(p));
}

}  // namespace repose::doe::detail
