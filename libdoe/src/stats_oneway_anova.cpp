#include "repose/doe/stats_oneway_anova.h"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "repose/doe/stats_distributions.h"
#include "stats_checks.h"

namespace repose::doe {

OneWayAnova oneWayAnova(const std::vector<std::vector<double>>& groups, const std::vector<std::string>& labels) {
  const std::string test = "one-way ANOVA";
  if (groups.size() < 2)
    throw std::invalid_argument(test + " needs at least 2 groups, got " + std::to_string(groups.size()));
  if (!labels.empty() && labels.size() != groups.size())
    throw std::invalid_argument(test + ": " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(groups.size()) + " groups");
  std::size_t N = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::string name = labels.empty() ? "group " + std::to_string(g + 1) : "group '" + labels[g] + "'";
    if (groups[g].empty()) throw std::invalid_argument(test + ": " + name + " has no values");
    detail::requireFinite(groups[g], test + " (" + name + ")");
    N += groups[g].size();
  }
  const std::size_t k = groups.size();
  if (N <= k)
    throw std::invalid_argument(test + " needs more values than groups, got " + std::to_string(N) + " values in " +
                                std::to_string(k) + " groups");

  // Centred two-pass sums about a pivot (the first value), in long double: data such as NIST's
  // SmLs series (1e12 + small increments) keep their spread instead of cancelling.
  const long double pivot = groups[0][0];
  long double grand = 0;
  OneWayAnova r;
  std::vector<long double> means(k);
  for (std::size_t g = 0; g < k; ++g) {
    long double s = 0;
    for (double v : groups[g]) s += v - pivot;
    means[g] = s / static_cast<long double>(groups[g].size());
    long double c = 0;
    for (double v : groups[g]) c += (v - pivot) - means[g];
    means[g] += c / static_cast<long double>(groups[g].size());
    grand += means[g] * static_cast<long double>(groups[g].size());
  }
  grand /= static_cast<long double>(N);
  long double ssWithin = 0, ssBetween = 0;
  for (std::size_t g = 0; g < k; ++g) {
    long double ss = 0;
    for (double v : groups[g]) {
      const long double d = (v - pivot) - means[g];
      ss += d * d;
    }
    ssWithin += ss;
    const long double dm = means[g] - grand;
    ssBetween += static_cast<long double>(groups[g].size()) * dm * dm;
    const std::size_t n = groups[g].size();
    r.groups.push_back(
        {labels.empty() ? std::to_string(g + 1) : labels[g], n, static_cast<double>(means[g] + pivot),
         n > 1 ? static_cast<double>(ss / static_cast<long double>(n - 1)) : std::numeric_limits<double>::quiet_NaN()});
  }
  r.between = {static_cast<double>(ssBetween), static_cast<double>(k - 1), static_cast<double>(ssBetween / (k - 1))};
  r.within = {static_cast<double>(ssWithin), static_cast<double>(N - k), static_cast<double>(ssWithin / (N - k))};
  r.total = {static_cast<double>(ssBetween + ssWithin), static_cast<double>(N - 1),
             std::numeric_limits<double>::quiet_NaN()};
  if (ssWithin == 0)
    throw std::invalid_argument(test + ": every group is constant (within-group sum of squares 0), F is undefined");
  r.F = r.between.meanSquare / r.within.meanSquare;
  r.p = fisherFSurvival(r.F, r.between.df, r.within.df);
  r.rSquared = r.total.sumOfSquares > 0 ? r.between.sumOfSquares / r.total.sumOfSquares : 0;
  r.residualSd = std::sqrt(r.within.meanSquare);
  return r;
}

OneWayAnova oneWayAnova(std::span<const double> values, const std::vector<std::string>& groupOfValue) {
  if (values.size() != groupOfValue.size())
    throw std::invalid_argument("one-way ANOVA: " + std::to_string(values.size()) + " values but " +
                                std::to_string(groupOfValue.size()) + " group labels");
  std::vector<std::string> labels;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<double>> groups;
  for (std::size_t i = 0; i < values.size(); ++i) {
    auto [it, added] = index.emplace(groupOfValue[i], groups.size());
    if (added) {
      labels.push_back(groupOfValue[i]);
      groups.emplace_back();
    }
    groups[it->second].push_back(values[i]);
  }
  return oneWayAnova(groups, labels);
}

}  // namespace repose::doe
