#include "tail_probability.h"

#include <cmath>
#include <limits>

#include <gsl/gsl_cdf.h>

namespace repose::doe::detail {

double fUpperTail(double F, double df1, double df2) {
  if (std::isnan(F) || df1 <= 0 || df2 <= 0) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(F)) return 0;
  return gsl_cdf_fdist_Q(F, df1, df2);
}

double tTwoSided(double t, double df) {
  if (std::isnan(t) || df <= 0) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(t)) return 0;
  return 2 * gsl_cdf_tdist_Q(std::abs(t), df);
}

}  // namespace repose::doe::detail
