#include <cmath>

#include "repose/doe/stats_describe.h"
#include "repose/doe/stats_distributions.h"
#include "repose/doe/stats_normality.h"
#include "stats_checks.h"

namespace repose::doe {

namespace {

// p-value of the modified statistic A*² for the normal case with both parameters estimated:
// D'Agostino & Stephens (1986), Table 4.9, as nortest::ad.test.
double andersonDarlingP(double AA) {
  if (AA < 0.2) return 1 - std::exp(-13.436 + 101.14 * AA - 223.73 * AA * AA);
  if (AA < 0.34) return 1 - std::exp(-8.318 + 42.796 * AA - 59.938 * AA * AA);
  if (AA < 0.6) return std::exp(0.9177 - 4.279 * AA - 1.38 * AA * AA);
  if (AA < 10) return std::exp(1.2937 - 5.709 * AA + 0.0186 * AA * AA);
  return 3.7e-24;
}

}  // namespace

AndersonDarling andersonDarling(std::span<const double> x) {
  const std::string test = "Anderson-Darling test";
  const auto z = detail::standardizedSorted(x, 8, test);
  const std::size_t n = z.size();
  // A² = −n − (1/n) Σ (2i − 1) [ln Φ(z_(i)) + ln(1 − Φ(z_(n+1−i)))]  (Anderson & Darling 1954)
  double h = 0;
  for (std::size_t i = 0; i < n; ++i) {
    h += (2.0 * static_cast<double>(i + 1) - 1) * (std::log(normalCdf(z[i])) + std::log(normalSurvival(z[n - 1 - i])));
  }
  const double dn = static_cast<double>(n);
  AndersonDarling r;
  r.n = n;
  r.A = -dn - h / dn;
  r.AModified = (1 + 0.75 / dn + 2.25 / (dn * dn)) * r.A;
  r.p = andersonDarlingP(r.AModified);
  return r;
}

}  // namespace repose::doe
