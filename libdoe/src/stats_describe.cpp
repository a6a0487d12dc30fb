#include "repose/doe/stats_describe.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "stats_checks.h"

namespace repose::doe {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Two-pass mean and sum of squared deviations, in long double: the second pass removes most
// of the first pass's rounding error (Chan, Golub & LeVeque 1983).
void meanAndSumSquares(std::span<const double> x, double& mean, double& ss) {
  long double sum = 0;
  for (double v : x) sum += v;
  long double m = sum / static_cast<long double>(x.size());
  long double corr = 0, sq = 0;
  for (double v : x) {
    const long double d = v - m;
    corr += d;
    sq += d * d;
  }
  m += corr / static_cast<long double>(x.size());
  sq -= corr * corr / static_cast<long double>(x.size());
  mean = static_cast<double>(m);
  ss = static_cast<double>(sq);
}

// Order statistic x_(k), 1-based, clamped to the sample (R pads the sorted sample the same way).
double orderStat(const std::vector<double>& s, long k) {
  const long n = static_cast<long>(s.size());
  return s[static_cast<std::size_t>(std::clamp(k, 1L, n) - 1)];
}

// Hyndman & Fan (1996) definitions as R's quantile.default implements them.
double sortedQuantile(const std::vector<double>& s, double p, QuantileType type) {
  const double n = static_cast<double>(s.size());
  const int t = static_cast<int>(type);
  constexpr double fuzz = 4 * std::numeric_limits<double>::epsilon();
  if (t == 7) {
    const double index = 1 + (n - 1) * p;
    const long lo = static_cast<long>(std::floor(index));
    const long hi = static_cast<long>(std::ceil(index));
    const double h = index - static_cast<double>(lo);
    const double xlo = orderStat(s, lo), xhi = orderStat(s, hi);
    return (h > 0 && xhi != xlo) ? (1 - h) * xlo + h * xhi : xlo;
  }
  double nppm = 0, h = 0;
  long j = 0;
  if (t <= 3) {
    // Discontinuous definitions: nppm = n p + m with m = 0 (types 1, 2) or −1/2 (type 3).
    nppm = t == 3 ? n * p - 0.5 : n * p;
    j = static_cast<long>(std::floor(nppm + fuzz));
    if (t == 1)
      h = nppm > static_cast<double>(j) ? 1 : 0;
    else if (t == 2)
      h = ((nppm > static_cast<double>(j) ? 1 : 0) + 1) / 2.0;
    else
      h = (nppm != static_cast<double>(j) || (j % 2) == 1) ? 1 : 0;
  } else {
    // Continuous definitions: p_k = (k − a) / (n + 1 − a − b).
    double a = 0, b = 0;
    switch (t) {
      case 4:
        a = 0, b = 1;
        break;
      case 5:
        a = b = 0.5;
        break;
      case 6:
        a = b = 0;
        break;
      case 8:
        a = b = 1.0 / 3;
        break;
      default:
        a = b = 3.0 / 8;
        break;  // type 9
    }
    nppm = a + p * (n + 1 - a - b);
    j = static_cast<long>(std::floor(nppm + fuzz));
    h = nppm - static_cast<double>(j);
    if (std::fabs(h) < fuzz) h = 0;
  }
  const double xj = orderStat(s, j), xj1 = orderStat(s, j + 1);
  if (h == 0) return xj;
  if (h == 1) return xj1;
  return xj == xj1 ? xj : (1 - h) * xj + h * xj1;
}

std::vector<double> checkedSortedAny(std::span<const double> x, const std::string& what) {
  if (x.empty()) throw std::invalid_argument(what + " needs at least 1 value, got 0");
  return detail::checkedSorted(x, 1, what);
}

double median(const std::vector<double>& s, std::size_t from, std::size_t count) {
  const std::size_t mid = from + count / 2;
  return count % 2 == 1 ? s[mid] : 0.5 * (s[mid - 1] + s[mid]);
}

}  // namespace

SampleSummary summarize(std::span<const double> x) {
  if (x.empty()) throw std::invalid_argument("summary statistics need at least 1 value, got 0");
  detail::requireFinite(x, "summary statistics");
  SampleSummary s;
  s.n = x.size();
  double ss = 0;
  meanAndSumSquares(x, s.mean, ss);
  s.variance = s.n > 1 ? ss / static_cast<double>(s.n - 1) : kNaN;
  return s;
}

double quantile(std::span<const double> x, double p, QuantileType type) {
  if (!(p >= 0 && p <= 1))
    throw std::invalid_argument("quantile: probability must be in [0, 1], got " + detail::formatValue(p));
  const int t = static_cast<int>(type);
  if (t < 1 || t > 9) throw std::invalid_argument("quantile: type must be 1 to 9, got " + std::to_string(t));
  return sortedQuantile(checkedSortedAny(x, "quantile"), p, type);
}

FiveNumber fiveNumber(std::span<const double> x) {
  const auto s = checkedSortedAny(x, "five-number summary");
  const std::size_t n = s.size();
  // Tukey (1977): each half holds the median when n is odd, so its size is ceil(n / 2).
  const std::size_t half = (n + 1) / 2;
  return {s.front(), median(s, 0, half), median(s, 0, n), median(s, n - half, half), s.back()};
}

Description describe(std::span<const double> x, QuantileType quantileType) {
  const auto s = checkedSortedAny(x, "descriptive statistics");
  const SampleSummary sum = summarize(x);
  Description d;
  d.n = sum.n;
  d.mean = sum.mean;
  d.variance = sum.variance;
  d.sd = std::sqrt(sum.variance);
  d.min = s.front();
  d.max = s.back();
  d.q1 = sortedQuantile(s, 0.25, quantileType);
  d.median = sortedQuantile(s, 0.5, quantileType);
  d.q3 = sortedQuantile(s, 0.75, quantileType);
  d.iqr = d.q3 - d.q1;
  d.cv = d.mean != 0 ? d.sd / std::fabs(d.mean) : kNaN;
  d.quantileType = quantileType;
  return d;
}

}  // namespace repose::doe
