#pragma once

#include <span>
#include <string>
#include <vector>

namespace repose::doe {

/// One-way analysis of variance of k groups (fixed effects): between- and within-group sums of
/// squares from centred two-pass sums, F = MS_between / MS_within with (k − 1, N − k) df.
struct OneWayAnova {
  struct Source {
    double sumOfSquares = 0;  ///< SS
    double df = 0;            ///< degrees of freedom
    double meanSquare = 0;    ///< SS / df (NaN for the total row)
  };
  struct Group {
    std::string label;    ///< group name
    std::size_t n = 0;    ///< group size
    double mean = 0;      ///< group mean
    double variance = 0;  ///< group sample variance (NaN when n = 1)
  };
  Source between;             ///< between groups (the treatment)
  Source within;              ///< within groups (the residual)
  Source total;               ///< corrected total
  double F = 0;               ///< MS_between / MS_within
  double p = 0;               ///< P(F' >= F)
  double rSquared = 0;        ///< SS_between / SS_total
  double residualSd = 0;      ///< sqrt(MS_within)
  std::vector<Group> groups;  ///< in the order given (or of first appearance of a label)
};

/// From groups given as separate samples; `labels` (optional) names them. Needs k >= 2 groups,
/// each non-empty, N > k values, all finite; throws std::invalid_argument otherwise.
OneWayAnova oneWayAnova(const std::vector<std::vector<double>>& groups, const std::vector<std::string>& labels = {});
/// From values and a parallel list of group labels (as a CSV's value and group columns).
OneWayAnova oneWayAnova(std::span<const double> values, const std::vector<std::string>& groupOfValue);

}  // namespace repose::doe
