#pragma once

// Upper-tail probabilities for the regression tables, from GSL (kept out of public headers).
namespace repose::doe::detail {

/// P(F' > F) for F' ~ F(df1, df2); NaN when F is NaN.
double fUpperTail(double F, double df1, double df2);
/// Two-sided P(|T| > |t|) for T ~ t(df); NaN when t is NaN.
double tTwoSided(double t, double df);

}  // namespace repose::doe::detail
