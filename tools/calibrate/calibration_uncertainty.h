#pragma once

#include <cstddef>

#include <nlohmann/json.hpp>

#include "calibration_stages.h"
#include "repose/doe/analysis.h"

// The uncertainty of a calibration's answer for its report (docs/CALIBRATE.md "Report").
namespace repose::cli {

/// report.json's surface/uncertainty: "chosen", the fitted surface's prediction at the chosen
/// point (predicted_deg, se_mean_deg, ci_deg, se_run_deg and pi_run_deg for one new run,
/// se_mean_of_repeats_deg and pi_mean_of_repeats_deg for the mean of `repeats` runs, df,
/// confidence 0.95); "alternatives", up to `count` points spread evenly along the target curve
/// (its ends included), each {"point", "predicted_deg", "se_mean_deg", "pi_run_deg"}. Intervals
/// are null where the fit leaves no residual degrees of freedom.
nlohmann::json surfaceUncertaintyJson(const SurfaceAnalysis& s, std::size_t repeats, std::size_t count = 5);

/// report.json's surface/band: the quadratic's settings consistent with the target, on the plane
/// of the surface's first two factors (the others at the chosen point), where
/// |ŷ − target| <= t(0.975, df) √(SE(ŷ)² + targetSe²): the same band as the sequential strategy's
/// (calibration_band.h), so that the two answers compare as sets. Null where the fit leaves no
/// residual degrees of freedom.
nlohmann::json surfaceBandJson(const SurfaceAnalysis& s, double target, double targetSe);

/// A fit's residual diagnostics: {"fitted", "residuals"} per run, in run order (the observed
/// value is their sum).
nlohmann::json residualsJson(const doe::Analysis& a);

}  // namespace repose::cli
