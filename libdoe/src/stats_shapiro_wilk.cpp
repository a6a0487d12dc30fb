#include <cmath>
#include <numbers>
#include <vector>

#include "repose/doe/stats_distributions.h"
#include "repose/doe/stats_normality.h"
#include "stats_checks.h"

namespace repose::doe {

namespace {

// c[0] + c[1] x + c[2] x² + ...
template <std::size_t N>
double polynomial(const double (&c)[N], double x) {
  double r = 0;
  for (std::size_t i = N; i-- > 0;) r = r * x + c[i];
  return r;
}

// Royston (1992), eq. 3 and 4: corrections to the two largest coefficients in u = 1/sqrt(n).
constexpr double kAn[] = {0.0, 0.221157, -0.147981, -2.071190, 4.434685, -2.706056};
constexpr double kAn1[] = {0.0, 0.042981, -0.293762, -1.752461, 5.682633, -3.582633};
// Royston (1995, AS R94): mean and log-sd of the normalising transformation of W.
constexpr double kGamma[] = {-2.273, 0.459};                            // n <= 11, in n
constexpr double kMuSmall[] = {0.5440, -0.39978, 0.025054, -6.714e-4};  // n <= 11, in n
constexpr double kSigmaSmall[] = {1.3822, -0.77857, 0.062767, -0.0020322};
constexpr double kMuLarge[] = {-1.5861, -0.31082, -0.083751, 0.0038915};  // n >= 12, in ln n
constexpr double kSigmaLarge[] = {-0.4803, -0.082676, 0.0030302};

// The n/2 positive coefficients a_n, a_{n−1}, ... of the largest order statistics.
std::vector<double> coefficients(std::size_t n) {
  const std::size_t half = n / 2;
  std::vector<double> a(half);
  if (n == 3) {
    a[0] = std::numbers::sqrt2 / 2;
    return a;
  }
  // Blom's approximation of the expected normal order statistics, m_i = Φ⁻¹((i − 3/8)/(n + 1/4)),
  // for the upper half (positive, largest first).
  const double dn = static_cast<double>(n);
  std::vector<double> m(half);
  double mm = 0;
  for (std::size_t i = 0; i < half; ++i) {
    m[i] = -normalQuantile((static_cast<double>(i + 1) - 0.375) / (dn + 0.25));
    mm += 2 * m[i] * m[i];
  }
  const double u = 1 / std::sqrt(dn), rootMm = std::sqrt(mm);
  a[0] = m[0] / rootMm + polynomial(kAn, u);
  std::size_t first = 1;
  double phi = 0;
  if (n > 5) {
    a[1] = m[1] / rootMm + polynomial(kAn1, u);
    phi = (mm - 2 * m[0] * m[0] - 2 * m[1] * m[1]) / (1 - 2 * a[0] * a[0] - 2 * a[1] * a[1]);
    first = 2;
  } else {
    phi = (mm - 2 * m[0] * m[0]) / (1 - 2 * a[0] * a[0]);
  }
  for (std::size_t i = first; i < half; ++i) a[i] = m[i] / std::sqrt(phi);
  return a;
}

}  // namespace

ShapiroWilk shapiroWilk(std::span<const double> x) {
  const std::string test = "Shapiro-Wilk test";
  const auto s = detail::checkedSorted(x, 3, test);
  const std::size_t n = s.size();
  if (n > 5000) throw std::invalid_argument(test + " takes at most 5000 values, got " + std::to_string(n));
  detail::requireNotConstant(s, test);

  // W as the squared correlation of the data with the antisymmetric coefficient vector, on
  // data centred and scaled by the range; 1 − W is formed directly so W near 1 keeps its digits.
  const auto a = coefficients(n);
  const double range = s.back() - s.front();
  double mean = 0;
  // Shifted by the minimum first (W does not depend on location), so that data with a large
  // offset, e.g. 1e6 + small spread, keep their digits.
  for (double v : s) mean += (v - s.front()) / range;
  mean /= static_cast<double>(n);
  double ssa = 0, ssx = 0, sax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t mirror = n - 1 - i;
    const double ai = i < mirror ? -a[i] : (i > mirror ? a[mirror] : 0.0);
    const double xi = (s[i] - s.front()) / range - mean;
    ssa += ai * ai;
    ssx += xi * xi;
    sax += ai * xi;
  }
  const double root = std::sqrt(ssa * ssx);
  const double oneMinusW = (root - sax) * (root + sax) / (ssa * ssx);
  ShapiroWilk r;
  r.n = n;
  r.W = 1 - oneMinusW;

  const double dn = static_cast<double>(n);
  if (n == 3) {
    // Exact distribution for n = 3 (Shapiro & Wilk 1965): p = 6/π (asin √W − asin √(3/4)).
    r.p = std::max(0.0, 6 / std::numbers::pi * (std::asin(std::sqrt(r.W)) - std::numbers::pi / 3));
    return r;
  }
  double y = std::log(oneMinusW), mu = 0, sigma = 0;
  if (n <= 11) {
    const double gamma = polynomial(kGamma, dn);
    if (y >= gamma) {  // beyond the transformation's range: W is as small as it gets
      r.p = 1e-99;
      return r;
    }
    y = -std::log(gamma - y);
    mu = polynomial(kMuSmall, dn);
    sigma = std::exp(polynomial(kSigmaSmall, dn));
  } else {
    const double ln = std::log(dn);
    mu = polynomial(kMuLarge, ln);
    sigma = std::exp(polynomial(kSigmaLarge, ln));
  }
  r.p = normalSurvival(y, mu, sigma);
  return r;
}

}  // namespace repose::doe
