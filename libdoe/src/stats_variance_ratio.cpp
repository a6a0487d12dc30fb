#include "repose/doe/stats_variance_ratio.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "repose/doe/stats_distributions.h"
#include "stats_checks.h"

namespace repose::doe {

namespace {

void requireSummary(const SampleSummary& s, const char* which) {
  const std::string test = "F-test of variances";
  if (s.n < 2)
    throw std::invalid_argument(test + " needs at least 2 values in the " + which + " sample, got " +
                                std::to_string(s.n));
  if (!(s.variance >= 0) || !std::isfinite(s.variance) || !std::isfinite(s.mean))
    throw std::invalid_argument(test + ": the " + which + " sample's variance must be finite and >= 0, got " +
                                detail::formatValue(s.variance));
}

}  // namespace

VarianceFTest varianceFTest(const SampleSummary& x, const SampleSummary& y, const VarianceFTestOptions& o) {
  const std::string test = "F-test of variances";
  requireSummary(x, "first");
  requireSummary(y, "second");
  if (y.variance == 0)
    throw std::invalid_argument(test + ": the second sample's variance is 0 (constant data), F is undefined");
  if (!(o.ratio > 0) || !std::isfinite(o.ratio))
    throw std::invalid_argument(test + ": the hypothesised ratio must be positive, got " +
                                detail::formatValue(o.ratio));
  detail::requireProbability(o.confidence, "confidence", test);
  detail::requireProbability(o.alpha, "alpha", test);

  VarianceFTest r;
  r.df1 = static_cast<double>(x.n - 1);
  r.df2 = static_cast<double>(y.n - 1);
  r.varianceRatio = x.variance / y.variance;
  r.F = r.varianceRatio / o.ratio;
  r.pLower = fisherFCdf(r.F, r.df1, r.df2);
  r.pUpper = fisherFSurvival(r.F, r.df1, r.df2);
  r.pTwoSided = std::min(1.0, 2 * std::min(r.pLower, r.pUpper));
  r.criticalLower = fisherFQuantile(o.alpha, r.df1, r.df2);
  r.criticalUpper = fisherFQuantile(1 - o.alpha, r.df1, r.df2);
  r.criticalTwoSidedLower = fisherFQuantile(o.alpha / 2, r.df1, r.df2);
  r.criticalTwoSidedUpper = fisherFQuantile(1 - o.alpha / 2, r.df1, r.df2);
  // Excel's ToolPak reports the tail on the side of the observed ratio.
  r.pOneSidedExcel = r.F < 1 ? r.pLower : r.pUpper;
  r.criticalOneSidedExcel = r.F < 1 ? r.criticalLower : r.criticalUpper;
  // R var.test: the interval for σx²/σy² inverts the F pivot.
  const double beta = (1 - o.confidence) / 2;
  r.confidenceInterval = {r.varianceRatio / fisherFQuantile(1 - beta, r.df1, r.df2),
                          r.varianceRatio / fisherFQuantile(beta, r.df1, r.df2)};
  r.confidence = o.confidence;
  r.alpha = o.alpha;
  return r;
}

VarianceFTest varianceFTest(std::span<const double> x, std::span<const double> y, const VarianceFTestOptions& o) {
  detail::requireSize(x, 2, "F-test of variances (first sample)");
  detail::requireSize(y, 2, "F-test of variances (second sample)");
  return varianceFTest(summarize(x), summarize(y), o);
}

}  // namespace repose::doe
