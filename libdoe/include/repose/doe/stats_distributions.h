#pragma once

// Distribution functions used by the statistical tests, on GSL (kept out of this header).
// Names say the distribution and the tail: `Cdf` = P(X <= x), `Survival` = P(X > x),
// `Quantile` = the x with P(X <= x) = p. Arguments out of range throw std::invalid_argument.
namespace repose::doe {

/// Normal distribution with the given mean and standard deviation (> 0).
double normalCdf(double x, double mean = 0, double sd = 1);
double normalSurvival(double x, double mean = 0, double sd = 1);
double normalQuantile(double p, double mean = 0, double sd = 1);

/// Student's t with `df` > 0 degrees of freedom (need not be an integer: Welch's df).
double studentTCdf(double t, double df);
double studentTSurvival(double t, double df);
double studentTQuantile(double p, double df);

/// Fisher's F with df1, df2 > 0.
double fisherFCdf(double f, double df1, double df2);
double fisherFSurvival(double f, double df1, double df2);
double fisherFQuantile(double p, double df1, double df2);

/// Chi-square with df > 0.
double chiSquareCdf(double x, double df);
double chiSquareSurvival(double x, double df);
double chiSquareQuantile(double p, double df);

/// Beta(a, b) quantile, a, b > 0.
double betaQuantile(double p, double a, double b);

}  // namespace repose::doe
