#pragma once

#include <span>

#include <opencv2/core/types.hpp>

namespace repose::image {

/// Ordinary least-squares line y = slope · x + intercept through boundary points (pixels).
struct LineFit {
  double slope = 0;        ///< dy/dx
  double intercept = 0;    ///< y at x = 0 [px]
  double r2 = 0;           ///< coefficient of determination of y on x
  double rmsResidual = 0;  ///< RMS vertical residual [px]
  int points = 0;          ///< points used
  /// Standard error of the slope from the residuals, widened for their correlation from one
  /// point to the next (below); NaN for fewer than 3 points.
  double slopeSe = 0;
  /// Lag-1 autocorrelation of the residuals in the order the points were given, clamped to
  /// [0, 0.99].
  double residualLag1 = 0;
};

/// Fits y on x. Throws std::invalid_argument for fewer than 2 points or all x equal.
///
/// slopeSe = √(SSE / (n − 2) / Sxx) · √((1 + ρ) / (1 − ρ)), ρ = residualLag1: the textbook
/// standard error for independent residuals, with the sample size cut to the effective
/// n·(1 − ρ)/(1 + ρ) of an AR(1) series (Bayley & Hammersley 1946). Boundary points are one per
/// image row, and a seed on the outline moves many neighbouring rows alike: on the synthetic heaps
/// of docs/IMAGE.md the plain formula put 60 % of the true errors within 1.96 SE, this one 93 %.
LineFit fitLeastSquares(std::span<const cv::Point2d> points);

/// Robust line through the points: Huber M-estimator on orthogonal distances (cv::fitLine,
/// DIST_HUBER), reported as y = slope · x + intercept with R², RMS and the slope's standard
/// error (as fitLeastSquares computes it, an approximation for this fit) of the vertical residuals.
/// Throws std::invalid_argument for fewer than 2 points or a vertical line.
LineFit fitHuber(std::span<const cv::Point2d> points);

/// Repose angle [deg] of a boundary line: atan|k| · 180/π.
double reposeAngleDeg(double slope);

}  // namespace repose::image
