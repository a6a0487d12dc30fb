#pragma once

#include <cstddef>
#include <functional>
#include <span>

// Kolmogorov–Smirnov tests as R's ks.test (R 4.2): one sample against a fully specified
// continuous distribution, and two samples against each other.
namespace repose::doe {

/// Which difference the test looks for. For one sample: TwoSided D = sup |F_n − F|, Greater
/// D⁺ = sup (F_n − F), Less D⁻ = sup (F − F_n). For two samples F_x − F_y in place of F_n − F.
enum class Alternative { TwoSided, Less, Greater };

/// How the p-value is computed. Auto follows R: exact for one sample when n < 100 and there are
/// no ties, for two samples when n_x · n_y < 10000 (with ties, conditional on them).
enum class KsMethod { Auto, Exact, Asymptotic };

struct KsOptions {
  Alternative alternative = Alternative::TwoSided;
  KsMethod method = KsMethod::Auto;
};

struct KolmogorovSmirnov {
  std::size_t n1 = 0;  ///< size of the (first) sample
  std::size_t n2 = 0;  ///< size of the second sample; 0 for the one-sample test
  double D = 0;        ///< statistic for the chosen alternative
  double p = 0;        ///< p-value
  bool exact = false;  ///< whether p is exact (true) or asymptotic
  bool ties = false;   ///< whether the data hold ties
  Alternative alternative = Alternative::TwoSided;
};

/// One sample against the continuous distribution function `cdf`. Exact p: Marsaglia, Tsang &
/// Wang (2003) two-sided, Birnbaum & Tingey (1951) one-sided; asymptotic: Kolmogorov's limit.
KolmogorovSmirnov ksOneSample(std::span<const double> x, const std::function<double(double)>& cdf,
                              const KsOptions& options = {});
/// One sample against the normal distribution with the given mean and sd (> 0).
KolmogorovSmirnov ksOneSampleNormal(std::span<const double> x, double mean, double sd, const KsOptions& options = {});
/// Two samples (Smirnov's test). Exact p by the lattice-path recursion of Schröer & Trenkler
/// (1995) in Viehmann's (2021) upper-tail form, conditional on ties; asymptotic: Kolmogorov's
/// limit at sqrt(n_x n_y / (n_x + n_y)) D, or exp(−2 n D²) one-sided.
KolmogorovSmirnov ksTwoSample(std::span<const double> x, std::span<const double> y, const KsOptions& options = {});

}  // namespace repose::doe
