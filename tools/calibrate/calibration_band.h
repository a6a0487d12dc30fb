#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "repose/doe/coding.h"

// The band of settings consistent with the target (docs/SEQUENTIAL.md), as report.json holds it
// for either strategy: the sequential search's surrogate and the paper's quadratic surface, so
// that the two answers can be compared as sets.
namespace repose::cli {

/// A model's mean response at a point and the standard error of that mean.
struct BandPrediction {
  double mean = 0;
  double sd = 0;
};
/// The model at a point of the box's factors, in actual units.
using BandPredictor = std::function<BandPrediction(const std::vector<double>& point)>;

/// How the band is cut: |mean − target| <= quantile · √(sd² + targetSe²).
struct BandRule {
  double target = 0;
  double targetSe = 0;     ///< the lab mean's standard error
  double quantile = 1.96;  ///< z for a surrogate, Student's t on the fit's df for a regression
  double confidence = 0.95;
};

/// {"plane": [two names, or one], "fixed": {name: value} (the box's other factors, at `chosen`),
/// "axes": [[values] per plane factor], "mean_deg", "sd_deg", "in_band" (rows over the second
/// axis, columns over the first), "points": [[plane values] of the grid points in the band],
/// "confidence", "quantile"} on a `grid` × `grid` grid over the plane factors' boxes.
nlohmann::json bandJson(const std::vector<doe::Factor>& box, const std::vector<std::size_t>& plane,
                        const std::vector<double>& chosen, const BandPredictor& predict, const BandRule& rule,
                        std::size_t grid = 41);

}  // namespace repose::cli
