#include <algorithm>
#include <cmath>

#include "repose/doe/stats_describe.h"
#include "repose/doe/stats_distributions.h"
#include "repose/doe/stats_normality.h"
#include "stats_checks.h"

namespace repose::doe {

namespace {

// Dallal & Wilkinson (1986) approximation of the Lilliefors p-value, with Stephens' (1974)
// modified statistic where that approximation is poor (p > 0.1), as nortest::lillie.test.
double lillieforsP(double D, std::size_t size) {
  const double n = static_cast<double>(size);
  // Beyond n = 100 the statistic is rescaled to n = 100 (Dallal & Wilkinson's table ends there).
  const double Kd = size <= 100 ? D : D * std::pow(n / 100, 0.49);
  const double nd = size <= 100 ? n : 100;
  double p = std::exp(-7.01256 * Kd * Kd * (nd + 2.78019) + 2.99587 * Kd * std::sqrt(nd + 2.78019) - 0.122119 +
                      0.974598 / std::sqrt(nd) + 1.67997 / nd);
  if (p <= 0.1) return p;
  const double K = (std::sqrt(n) - 0.01 + 0.85 / std::sqrt(n)) * D;
  if (K <= 0.302) return 1;
  if (K <= 0.5) return 2.76773 - 19.828315 * K + 80.709644 * K * K - 138.55152 * K * K * K + 81.218052 * std::pow(K, 4);
  if (K <= 0.9)
    return -4.901232 + 40.662806 * K - 97.490286 * K * K + 94.029866 * K * K * K - 32.355711 * std::pow(K, 4);
  if (K <= 1.31)
    return 6.198765 - 19.558097 * K + 23.186922 * K * K - 12.234627 * K * K * K + 2.423045 * std::pow(K, 4);
  return 0;
}

}  // namespace

Lilliefors lilliefors(std::span<const double> x) {
  const std::string test = "Lilliefors test";
  const auto z = detail::standardizedSorted(x, 5, test);
  const double n = static_cast<double>(z.size());
  double dPlus = 0, dMinus = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double F = normalCdf(z[i]);
    dPlus = std::max(dPlus, static_cast<double>(i + 1) / n - F);
    dMinus = std::max(dMinus, F - static_cast<double>(i) / n);
  }
  Lilliefors r;
  r.n = z.size();
  r.D = std::max(dPlus, dMinus);
  r.p = lillieforsP(r.D, z.size());
  return r;
}

}  // namespace repose::doe
