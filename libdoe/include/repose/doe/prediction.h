#pragma once

#include <cstddef>
#include <vector>

#include "repose/doe/analysis.h"

namespace repose::doe {

/// A model's prediction at one point with its standard errors and intervals, as Design-Expert's
/// point prediction and confirmation: the mean response there (CI) and the mean of `observations`
/// new runs there (PI). NaN where the fit leaves no residual degrees of freedom.
struct Prediction {
  double mean = 0;          ///< ŷ = xᵀb
  double seMean = 0;        ///< standard error of ŷ, √(xᵀ Cov(b) x)
  double sePrediction = 0;  ///< of the mean of `observations` new runs, √(MSE/observations + seMean²)
  std::size_t observations = 1;
  std::size_t df = 0;  ///< residual degrees of freedom (the t quantile's)
  double confidence = 0.95;
  double ciLow = 0, ciHigh = 0;  ///< ŷ ∓ t·seMean
  double piLow = 0, piHigh = 0;  ///< ŷ ∓ t·sePrediction
};

/// The prediction of `analysis` at `actualPoint` (one value per factor, actual units), its
/// two-sided `confidence` intervals with t(1 − (1 − confidence)/2, df residual).
/// Throws std::invalid_argument for a point of the wrong size, a confidence outside (0, 1) or
/// zero observations.
Prediction predictWithIntervals(const Analysis& analysis, const std::vector<double>& actualPoint,
                                double confidence = 0.95, std::size_t observations = 1);

}  // namespace repose::doe
