#include "repose/doe/stats_student_t.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "repose/doe/stats_distributions.h"
#include "stats_checks.h"

namespace repose::doe {

namespace {

void requireSummary(const SampleSummary& s, std::size_t atLeast, const std::string& test, const char* which) {
  const std::string in = *which ? std::string(" in the ") + which + " sample" : "";
  if (s.n < atLeast)
    throw std::invalid_argument(test + " needs at least " + std::to_string(atLeast) + " values" + in + ", got " +
                                std::to_string(s.n));
  if (!std::isfinite(s.mean)) throw std::invalid_argument(test + ": the mean is not finite");
  if (s.n > 1 && (!(s.variance >= 0) || !std::isfinite(s.variance)))
    throw std::invalid_argument(test + ": the variance" + in + " must be finite and >= 0, got " +
                                detail::formatValue(s.variance));
}

void requireOptions(const TTestOptions& o, const std::string& test) {
  if (!std::isfinite(o.mu)) throw std::invalid_argument(test + ": the hypothesised mean must be finite");
  detail::requireProbability(o.confidence, "confidence", test);
  detail::requireProbability(o.alpha, "alpha", test);
}

// Everything that follows from (estimate, standard error, df), as R's t.test.
TTest finish(TTestKind kind, double estimate, double se, double df, double scale, const TTestOptions& o,
             const std::string& test) {
  // R t.test: a standard error this small relative to the data means the data are constant.
  if (!(se > 10 * std::numeric_limits<double>::epsilon() * scale))
    throw std::invalid_argument(test + ": the data are essentially constant (standard error " +
                                detail::formatValue(se) + "), t is undefined");
  TTest r;
  r.kind = kind;
  r.estimate = estimate;
  r.mu = o.mu;
  r.standardError = se;
  r.df = df;
  r.dfSatterthwaite = df;
  r.t = (estimate - o.mu) / se;
  r.pLess = studentTCdf(r.t, df);
  r.pGreater = studentTSurvival(r.t, df);
  r.pOneSided = std::min(r.pLess, r.pGreater);
  r.pTwoSided = std::min(1.0, 2 * r.pOneSided);
  r.criticalTwoSided = studentTQuantile(1 - o.alpha / 2, df);
  r.criticalOneSided = studentTQuantile(1 - o.alpha, df);
  const double half = studentTQuantile(1 - (1 - o.confidence) / 2, df) * se;
  r.confidenceInterval = {estimate - half, estimate + half};
  r.confidence = o.confidence;
  r.alpha = o.alpha;
  return r;
}

double scaleOf(double a, double b) {
  return std::max(std::fabs(a), std::fabs(b));
}

}  // namespace

TTest welchTTest(const SampleSummary& x, const SampleSummary& y, const TTestOptions& o) {
  const std::string test = "Welch t-test";
  requireSummary(x, 2, test, "first");
  requireSummary(y, 2, test, "second");
  requireOptions(o, test);
  const double vx = x.variance / static_cast<double>(x.n), vy = y.variance / static_cast<double>(y.n);
  const double se = std::sqrt(vx + vy);
  // Welch (1947), Satterthwaite (1946): df = (vx + vy)² / (vx²/(n_x − 1) + vy²/(n_y − 1)).
  const double dfW =
      (vx + vy) * (vx + vy) / (vx * vx / static_cast<double>(x.n - 1) + vy * vy / static_cast<double>(y.n - 1));
  const double df = o.excelRoundedDf ? std::max(1.0, std::round(dfW)) : dfW;
  TTest r = finish(TTestKind::Welch, x.mean - y.mean, se, df, scaleOf(x.mean, y.mean), o, test);
  r.dfSatterthwaite = dfW;
  return r;
}

TTest pooledTTest(const SampleSummary& x, const SampleSummary& y, const TTestOptions& o) {
  const std::string test = "pooled t-test";
  requireSummary(x, 1, test, "first");
  requireSummary(y, 1, test, "second");
  requireOptions(o, test);
  if (x.n + y.n < 3)
    throw std::invalid_argument(test + " needs at least 3 values in all, got " + std::to_string(x.n + y.n));
  const double df = static_cast<double>(x.n + y.n - 2);
  double pooled = 0;
  if (x.n > 1) pooled += static_cast<double>(x.n - 1) * x.variance;
  if (y.n > 1) pooled += static_cast<double>(y.n - 1) * y.variance;
  pooled /= df;
  const double se = std::sqrt(pooled * (1.0 / static_cast<double>(x.n) + 1.0 / static_cast<double>(y.n)));
  return finish(TTestKind::Pooled, x.mean - y.mean, se, df, scaleOf(x.mean, y.mean), o, test);
}

TTest oneSampleTTest(const SampleSummary& x, const TTestOptions& o) {
  const std::string test = "one-sample t-test";
  requireSummary(x, 2, test, "");
  requireOptions(o, test);
  const double se = std::sqrt(x.variance / static_cast<double>(x.n));
  return finish(TTestKind::OneSample, x.mean, se, static_cast<double>(x.n - 1), std::fabs(x.mean), o, test);
}

TTest welchTTest(std::span<const double> x, std::span<const double> y, const TTestOptions& o) {
  detail::requireSize(x, 2, "Welch t-test (first sample)");
  detail::requireSize(y, 2, "Welch t-test (second sample)");
  return welchTTest(summarize(x), summarize(y), o);
}

TTest pooledTTest(std::span<const double> x, std::span<const double> y, const TTestOptions& o) {
  detail::requireSize(x, 1, "pooled t-test (first sample)");
  detail::requireSize(y, 1, "pooled t-test (second sample)");
  return pooledTTest(summarize(x), summarize(y), o);
}

TTest oneSampleTTest(std::span<const double> x, const TTestOptions& o) {
  detail::requireSize(x, 2, "one-sample t-test");
  return oneSampleTTest(summarize(x), o);
}

TTest pairedTTest(std::span<const double> x, std::span<const double> y, const TTestOptions& o) {
  const std::string test = "paired t-test";
  if (x.size() != y.size())
    throw std::invalid_argument(test + " needs samples of the same length, got " + std::to_string(x.size()) + " and " +
                                std::to_string(y.size()));
  detail::requireSize(x, 2, test);
  detail::requireFinite(x, test + " (first sample)");
  detail::requireFinite(y, test + " (second sample)");
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d[i] = x[i] - y[i];
  const SampleSummary s = summarize(d);
  requireOptions(o, test);
  return finish(TTestKind::Paired, s.mean, std::sqrt(s.variance / static_cast<double>(s.n)),
                static_cast<double>(s.n - 1), std::fabs(s.mean), o, test);
}

}  // namespace repose::doe
