#include "repose/doe/stats_distributions.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stats_checks.h"

namespace repose::doe {

namespace {

// GSL's default error handler aborts the process; the wrappers check their arguments instead
// and let GSL return NaN for anything left over.
void quietGsl() {
  static const bool once = [] {
    gsl_set_error_handler_off();
    return true;
  }();
  (void)once;
}

void requirePositive(double v, const char* what, const char* fn) {
  if (!(v > 0) || !std::isfinite(v))
    throw std::invalid_argument(std::string(fn) + ": " + what + " must be positive and finite, got " +
                                detail::formatValue(v));
}

void requireP(double p, const char* fn) {
  if (!(p >= 0 && p <= 1))
    throw std::invalid_argument(std::string(fn) + ": probability must be in [0, 1], got " + detail::formatValue(p));
}

// One or two Newton steps on a GSL quantile, in the tail where the probability is small, so
// that the quantile is as accurate as the distribution function (GSL stops at ~1e-10).
template <class Cdf, class Sf, class Pdf>
double polish(double x, double p, Cdf cdf, Sf sf, Pdf pdf) {
  if (!std::isfinite(x)) return x;
  for (int i = 0; i < 3; ++i) {
    const double d = pdf(x);
    if (!(d > 0)) break;
    const double step = p <= 0.5 ? (p - cdf(x)) / d : ((1 - p) - sf(x)) / -d;
    if (!std::isfinite(step)) break;
    x += step;
    if (std::fabs(step) <= 1e-15 * std::fabs(x)) break;
  }
  return x;
}

}  // namespace

double normalCdf(double x, double mean, double sd) {
  quietGsl();
  requirePositive(sd, "sd", "normalCdf");
  return gsl_cdf_gaussian_P(x - mean, sd);
}

double normalSurvival(double x, double mean, double sd) {
  quietGsl();
  requirePositive(sd, "sd", "normalSurvival");
  return gsl_cdf_gaussian_Q(x - mean, sd);
}

double normalQuantile(double p, double mean, double sd) {
  quietGsl();
  requirePositive(sd, "sd", "normalQuantile");
  requireP(p, "normalQuantile");
  return mean + sd * gsl_cdf_ugaussian_Pinv(p);
}

double studentTCdf(double t, double df) {
  quietGsl();
  requirePositive(df, "df", "studentTCdf");
  return gsl_cdf_tdist_P(t, df);
}

double studentTSurvival(double t, double df) {
  quietGsl();
  requirePositive(df, "df", "studentTSurvival");
  return gsl_cdf_tdist_Q(t, df);
}

double studentTQuantile(double p, double df) {
  quietGsl();
  requirePositive(df, "df", "studentTQuantile");
  requireP(p, "studentTQuantile");
  return polish(
      gsl_cdf_tdist_Pinv(p, df), p, [df](double x) { return gsl_cdf_tdist_P(x, df); },
      [df](double x) { return gsl_cdf_tdist_Q(x, df); }, [df](double x) { return gsl_ran_tdist_pdf(x, df); });
}

double fisherFCdf(double f, double df1, double df2) {
  quietGsl();
  requirePositive(df1, "df1", "fisherFCdf");
  requirePositive(df2, "df2", "fisherFCdf");
  return f <= 0 ? 0.0 : gsl_cdf_fdist_P(f, df1, df2);
}

double fisherFSurvival(double f, double df1, double df2) {
  quietGsl();
  requirePositive(df1, "df1", "fisherFSurvival");
  requirePositive(df2, "df2", "fisherFSurvival");
  return f <= 0 ? 1.0 : gsl_cdf_fdist_Q(f, df1, df2);
}

double fisherFQuantile(double p, double df1, double df2) {
  quietGsl();
  requirePositive(df1, "df1", "fisherFQuantile");
  requirePositive(df2, "df2", "fisherFQuantile");
  requireP(p, "fisherFQuantile");
  if (p == 0) return 0;
  return polish(
      gsl_cdf_fdist_Pinv(p, df1, df2), p, [=](double x) { return gsl_cdf_fdist_P(x, df1, df2); },
      [=](double x) { return gsl_cdf_fdist_Q(x, df1, df2); }, [=](double x) { return gsl_ran_fdist_pdf(x, df1, df2); });
}

double chiSquareCdf(double x, double df) {
  quietGsl();
  requirePositive(df, "df", "chiSquareCdf");
  return x <= 0 ? 0.0 : gsl_cdf_chisq_P(x, df);
}

double chiSquareSurvival(double x, double df) {
  quietGsl();
  requirePositive(df, "df", "chiSquareSurvival");
  return x <= 0 ? 1.0 : gsl_cdf_chisq_Q(x, df);
}

double chiSquareQuantile(double p, double df) {
  quietGsl();
  requirePositive(df, "df", "chiSquareQuantile");
  requireP(p, "chiSquareQuantile");
  if (p == 0) return 0;
  return polish(
      gsl_cdf_chisq_Pinv(p, df), p, [df](double x) { return gsl_cdf_chisq_P(x, df); },
      [df](double x) { return gsl_cdf_chisq_Q(x, df); }, [df](double x) { return gsl_ran_chisq_pdf(x, df); });
}

double betaQuantile(double p, double a, double b) {
  quietGsl();
  requirePositive(a, "a", "betaQuantile");
  requirePositive(b, "b", "betaQuantile");
  requireP(p, "betaQuantile");
  if (p == 0) return 0;
  if (p == 1) return 1;
  return polish(
      gsl_cdf_beta_Pinv(p, a, b), p, [=](double x) { return gsl_cdf_beta_P(x, a, b); },
      [=](double x) { return gsl_cdf_beta_Q(x, a, b); }, [=](double x) { return gsl_ran_beta_pdf(x, a, b); });
}

}  // namespace repose::doe
