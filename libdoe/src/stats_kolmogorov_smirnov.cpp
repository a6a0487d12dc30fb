#include "repose/doe/stats_kolmogorov_smirnov.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "repose/doe/stats_distributions.h"
#include "stats_checks.h"

namespace repose::doe {

namespace {

// Kolmogorov's limiting distribution P(√n D < x) = Σ_k (−1)^k exp(−2k²x²) (Durbin 1973), summed
// to a tolerance of 1e-6 as R's pkolmogorov_two_limit does, via the theta-function form for x < 1.
double kolmogorovLimitCdf(double x) {
  constexpr double tol = 1e-6;
  if (x <= 0) return 0;
  if (x < 1) {
    const int kMax = static_cast<int>(std::sqrt(2 - std::log(tol)));
    const double z = -(std::numbers::pi * std::numbers::pi / 8) / (x * x), w = std::log(x);
    double s = 0;
    for (int k = 1; k < kMax; k += 2) s += std::exp(k * k * z - w);
    return s * std::sqrt(2 * std::numbers::pi);
  }
  const double z = -2 * x * x;
  double sign = -1, previous = 0, sum = 1;
  for (int k = 1; std::fabs(previous - sum) > tol; ++k) {
    previous = sum;
    sum += 2 * sign * std::exp(z * k * k);
    sign = -sign;
  }
  return sum;
}

// Marsaglia, Tsang & Wang (2003): P(D_n < d) as the (k, k) element of H^n · n!/n^n, with H the
// m × m matrix of their eq. (2); exponents of ten are tracked apart to avoid overflow.
struct ScaledMatrix {
  std::vector<double> v;
  int exponent = 0;
};

std::vector<double> multiply(const std::vector<double>& A, const std::vector<double>& B, int m) {
  std::vector<double> C(static_cast<std::size_t>(m * m), 0.0);
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < m; ++k) {
      const double aik = A[static_cast<std::size_t>(i * m + k)];
      if (aik == 0) continue;
      for (int j = 0; j < m; ++j)
        C[static_cast<std::size_t>(i * m + j)] += aik * B[static_cast<std::size_t>(k * m + j)];
    }
  return C;
}

ScaledMatrix power(const std::vector<double>& H, int m, int n) {
  if (n == 1) return {H, 0};
  ScaledMatrix half = power(H, m, n / 2);
  ScaledMatrix r{multiply(half.v, half.v, m), 2 * half.exponent};
  if (n % 2 == 1) r.v = multiply(H, r.v, m);
  if (r.v[static_cast<std::size_t>((m / 2) * m + m / 2)] > 1e140) {
    for (double& e : r.v) e *= 1e-140;
    r.exponent += 140;
  }
  return r;
}

double kolmogorovExactCdf(int n, double d) {
  const int k = static_cast<int>(n * d) + 1, m = 2 * k - 1;
  const double h = k - n * d;
  std::vector<double> H(static_cast<std::size_t>(m * m));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) H[static_cast<std::size_t>(i * m + j)] = i - j + 1 < 0 ? 0 : 1;
  for (int i = 0; i < m; ++i) {
    H[static_cast<std::size_t>(i * m)] -= std::pow(h, i + 1);
    H[static_cast<std::size_t>((m - 1) * m + i)] -= std::pow(h, m - i);
  }
  H[static_cast<std::size_t>((m - 1) * m)] += 2 * h - 1 > 0 ? std::pow(2 * h - 1, m) : 0;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int g = 1; g <= i - j + 1; ++g) H[static_cast<std::size_t>(i * m + j)] /= g;
  ScaledMatrix Q = power(H, m, n);
  double s = Q.v[static_cast<std::size_t>((k - 1) * m + k - 1)];
  int exponent = Q.exponent;
  for (int i = 1; i <= n; ++i) {
    s = s * i / n;
    if (s < 1e-140) {
      s *= 1e140;
      exponent -= 140;
    }
  }
  return s * std::pow(10.0, exponent);
}

// Birnbaum & Tingey (1951): P(D⁺_n >= d) = d Σ_{j=0}^{⌊n(1−d)⌋} C(n, j) (1 − d − j/n)^{n−j} (d + j/n)^{j−1}.
double kolmogorovOneSidedExactSurvival(int n, double d) {
  const double dn = n;
  double p = 0;
  for (int j = 0; j <= static_cast<int>(std::floor(dn * (1 - d))); ++j) {
    const double logChoose = std::lgamma(dn + 1) - std::lgamma(j + 1.0) - std::lgamma(dn - j + 1);
    p += std::exp(logChoose + (dn - j) * std::log(1 - d - j / dn) + (j - 1) * std::log(d + j / dn));
  }
  return d * p;
}

double clamp01(double p) {
  return std::min(1.0, std::max(0.0, p));
}

bool hasTies(std::vector<double> s) {
  std::sort(s.begin(), s.end());
  return std::adjacent_find(s.begin(), s.end()) != s.end();
}

// P(D >= q) for two samples of sizes m and n, on the lattice of (i/m, j/n) paths: the
// upper-tail recursion of Viehmann (2021) for Schröer & Trenkler's (1995) counts. `boundary[k]`
// says whether a path may stop after k pooled observations (false inside a run of ties).
double smirnovExactSurvival(double q, int m, int n, const std::vector<bool>& boundary, bool twoSided) {
  const double md = m, nd = n;
  // Move q half a lattice step down so that rounding cannot turn an equality into an inequality.
  q = (0.5 + std::floor(q * md * nd - 1e-7)) / (md * nd);
  auto beyond = [&](int i, int j) {
    const double diff = i / md - j / nd;
    return (twoSided ? std::fabs(diff) : diff) >= q && boundary[static_cast<std::size_t>(i + j)];
  };
  std::vector<double> u(static_cast<std::size_t>(n + 1));
  u[0] = 0;
  for (int j = 1; j <= n; ++j) u[static_cast<std::size_t>(j)] = beyond(0, j) ? 1 : u[static_cast<std::size_t>(j - 1)];
  for (int i = 1; i <= m; ++i) {
    if (beyond(i, 0)) u[0] = 1;
    for (int j = 1; j <= n; ++j) {
      auto& uj = u[static_cast<std::size_t>(j)];
      if (beyond(i, j))
        uj = 1;
      else
        uj = (i * uj + j * u[static_cast<std::size_t>(j - 1)]) / static_cast<double>(i + j);
    }
  }
  return u[static_cast<std::size_t>(n)];
}

}  // namespace

KolmogorovSmirnov ksOneSample(std::span<const double> x, const std::function<double(double)>& cdf,
                              const KsOptions& options) {
  const std::string test = "Kolmogorov-Smirnov test";
  const auto s = detail::checkedSorted(x, 1, test);
  const int n = static_cast<int>(s.size());
  const double dn = n;
  double dPlus = 0, dMinus = 0;  // sup (F_n − F), sup (F − F_n)
  for (int i = 0; i < n; ++i) {
    const double F = cdf(s[static_cast<std::size_t>(i)]);
    if (!(F >= 0 && F <= 1))
      throw std::invalid_argument(test + ": the distribution function returned " + detail::formatValue(F));
    dPlus = std::max(dPlus, (i + 1) / dn - F);
    dMinus = std::max(dMinus, F - i / dn);
  }
  KolmogorovSmirnov r;
  r.n1 = s.size();
  r.alternative = options.alternative;
  r.ties = hasTies(s);
  r.D = options.alternative == Alternative::TwoSided  ? std::max(dPlus, dMinus)
        : options.alternative == Alternative::Greater ? dPlus
                                                      : dMinus;
  r.exact = options.method == KsMethod::Exact || (options.method == KsMethod::Auto && n < 100 && !r.ties);
  const bool two = options.alternative == Alternative::TwoSided;
  if (r.D <= 0)
    r.p = 1;
  else if (r.D > 1)
    r.p = 0;
  else if (r.exact)
    r.p = two ? 1 - kolmogorovExactCdf(n, r.D) : kolmogorovOneSidedExactSurvival(n, r.D);
  else
    r.p = two ? 1 - kolmogorovLimitCdf(std::sqrt(dn) * r.D) : std::exp(-2 * dn * r.D * r.D);
  r.p = clamp01(r.p);
  return r;
}

KolmogorovSmirnov ksOneSampleNormal(std::span<const double> x, double mean, double sd, const KsOptions& options) {
  if (!(sd > 0) || !std::isfinite(sd) || !std::isfinite(mean))
    throw std::invalid_argument(
        "Kolmogorov-Smirnov test: the normal distribution needs a finite mean and sd > 0, got mean " +
        detail::formatValue(mean) + ", sd " + detail::formatValue(sd));
  return ksOneSample(
      x, [=](double v) { return normalCdf(v, mean, sd); }, options);
}

KolmogorovSmirnov ksTwoSample(std::span<const double> x, std::span<const double> y, const KsOptions& options) {
  const std::string test = "two-sample Kolmogorov-Smirnov test";
  detail::requireSize(x, 1, test + " (first sample)");
  detail::requireSize(y, 1, test + " (second sample)");
  detail::requireFinite(x, test + " (first sample)");
  detail::requireFinite(y, test + " (second sample)");
  const int m = static_cast<int>(x.size()), n = static_cast<int>(y.size());
  struct Obs {
    double v;
    bool fromX;
  };
  std::vector<Obs> pooled;
  for (double v : x) pooled.push_back({v, true});
  for (double v : y) pooled.push_back({v, false});
  std::stable_sort(pooled.begin(), pooled.end(), [](const Obs& a, const Obs& b) { return a.v < b.v; });
  const std::size_t N = pooled.size();
  // boundary[k]: the ECDFs may be compared after the k-th pooled value (not inside a tie).
  std::vector<bool> boundary(N + 1, true);
  boundary[0] = false;
  bool ties = false;
  for (std::size_t k = 1; k < N; ++k)
    if (pooled[k - 1].v == pooled[k].v) {
      boundary[k] = false;
      ties = true;
    }
  double z = 0, zMax = 0, zMin = 0;  // F_x − F_y
  for (std::size_t k = 0; k < N; ++k) {
    z += pooled[k].fromX ? 1.0 / m : -1.0 / n;
    if (!boundary[k + 1]) continue;
    zMax = std::max(zMax, z);
    zMin = std::min(zMin, z);
  }
  KolmogorovSmirnov r;
  r.n1 = x.size();
  r.n2 = y.size();
  r.alternative = options.alternative;
  r.ties = ties;
  r.D = options.alternative == Alternative::TwoSided  ? std::max(zMax, -zMin)
        : options.alternative == Alternative::Greater ? zMax
                                                      : -zMin;
  r.exact = options.method == KsMethod::Exact ||
            (options.method == KsMethod::Auto && static_cast<double>(m) * static_cast<double>(n) < 10000);
  const bool two = options.alternative == Alternative::TwoSided;
  if (r.D <= 0) {
    r.p = 1;
  } else if (r.D > 1) {
    r.p = 0;
  } else if (r.exact) {
    // "less" looks at F_y − F_x: the same recursion with the samples' roles swapped.
    r.p = options.alternative == Alternative::Less ? smirnovExactSurvival(r.D, n, m, boundary, false)
                                                   : smirnovExactSurvival(r.D, m, n, boundary, two);
  } else {
    const double ne = static_cast<double>(m) * n / (m + n);
    r.p = two ? 1 - kolmogorovLimitCdf(std::sqrt(ne) * r.D) : std::exp(-2 * ne * r.D * r.D);
  }
  r.p = clamp01(r.p);
  return r;
}

}  // namespace repose::doe
